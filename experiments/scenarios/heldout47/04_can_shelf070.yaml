# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 04_can_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/04_can.obj, mass: 0.171, xy: [0.42, 0.086], yaw: 1.087, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.702, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.342}
method: ellipsoid
