# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 36_prism6_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/36_prism6.obj, mass: 0.061, xy: [0.532, 0.065], yaw: 2.364, max_regions: 1}
environment: {kind: table, height: 0.406, distance: 0.323}
method: ellipsoid
