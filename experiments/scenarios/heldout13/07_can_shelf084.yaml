# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 07_can_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/07_can.stl, mass: 0.218, xy: [0.415, -0.086], yaw: 1.905, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.837, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.32}
method: ellipsoid
