# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 38_prism6_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/38_prism6.stl, mass: 0.33, xy: [0.54, 0.011], yaw: 0.402, max_regions: 1}
environment: {kind: table, height: 0.613, distance: 0.332}
method: ellipsoid
