# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 01_can_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/01_can.obj, mass: 0.133, xy: [0.478, -0.057], yaw: 4.548, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.836, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.292}
method: ellipsoid
