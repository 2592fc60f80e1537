# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 32_can_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/32_can.obj, mass: 1.022, xy: [0.445, -0.043], yaw: 6.087, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.836, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.353}
method: ellipsoid
