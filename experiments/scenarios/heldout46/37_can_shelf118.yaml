# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 37_can_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/37_can.stl, mass: 0.735, xy: [0.516, -0.018], yaw: 0.604, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.176, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.375}
method: ellipsoid
