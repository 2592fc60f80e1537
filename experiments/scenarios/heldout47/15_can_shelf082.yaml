# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 15_can_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/15_can.obj, mass: 0.128, xy: [0.486, 0.092], yaw: 5.424, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.817, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.284}
method: ellipsoid
