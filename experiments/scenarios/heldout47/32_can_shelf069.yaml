# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 32_can_shelf069
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/32_can.obj, mass: 0.391, xy: [0.51, 0.015], yaw: 5.636, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.692, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.281}
method: ellipsoid
