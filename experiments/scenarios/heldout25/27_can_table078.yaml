# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 27_can_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/27_can.obj, mass: 0.97, xy: [0.441, -0.089], yaw: 3.587, max_regions: 1}
environment: {kind: table, height: 0.782, distance: 0.351}
method: ellipsoid
