# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 24_prism3_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/24_prism3.obj, mass: 0.066, xy: [0.417, -0.297], yaw: 5.332, max_regions: 1}
environment: {kind: table, height: 0.684, distance: 0.287}
method: ellipsoid
