# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 35_can_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/35_can.obj, mass: 0.625, xy: [0.436, -0.113], yaw: 3.852, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.674, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.345}
method: ellipsoid
