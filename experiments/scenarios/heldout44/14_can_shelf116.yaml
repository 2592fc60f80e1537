# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 14_can_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/14_can.obj, mass: 0.506, xy: [0.453, -0.197], yaw: 3.494, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.161, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.324}
method: ellipsoid
