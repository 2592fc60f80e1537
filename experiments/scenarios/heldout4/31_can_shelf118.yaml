# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 31_can_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/31_can.obj, mass: 0.107, xy: [0.528, 0.127], yaw: 6.111, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.184, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.287}
method: ellipsoid
