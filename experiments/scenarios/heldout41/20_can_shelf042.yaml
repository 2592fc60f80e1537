# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 20_can_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/20_can.stl, mass: 0.389, xy: [0.425, -0.007], yaw: 2.62, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.419, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.305}
method: ellipsoid
