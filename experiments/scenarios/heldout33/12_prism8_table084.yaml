# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 12_prism8_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/12_prism8.stl, mass: 0.433, xy: [0.423, 0.101], yaw: 3.543, max_regions: 1}
environment: {kind: table, height: 0.844, distance: 0.313}
method: ellipsoid
