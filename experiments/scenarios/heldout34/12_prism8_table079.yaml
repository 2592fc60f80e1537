# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 12_prism8_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/12_prism8.obj, mass: 0.166, xy: [0.509, 0.017], yaw: 3.196, max_regions: 1}
environment: {kind: table, height: 0.792, distance: 0.312}
method: ellipsoid
