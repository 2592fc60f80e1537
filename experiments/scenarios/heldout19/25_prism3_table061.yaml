# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 25_prism3_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/25_prism3.obj, mass: 0.424, xy: [0.487, 0.031], yaw: 3.509, max_regions: 1}
environment: {kind: table, height: 0.61, distance: 0.354}
method: ellipsoid
