# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 14_prism3_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/14_prism3.obj, mass: 0.137, xy: [0.406, -0.124], yaw: 5.259, max_regions: 1}
environment: {kind: table, height: 0.408, distance: 0.29}
method: ellipsoid
