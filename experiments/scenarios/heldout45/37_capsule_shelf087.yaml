# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 37_capsule_shelf087
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/37_capsule.stl, mass: 0.266, xy: [0.4, -0.107], yaw: 0.123, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.87, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.292}
method: ellipsoid
