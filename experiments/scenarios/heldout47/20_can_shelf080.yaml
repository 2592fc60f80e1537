# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 20_can_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/20_can.obj, mass: 0.172, xy: [0.481, 0.136], yaw: 5.292, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.804, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.369}
method: ellipsoid
