# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 24_can_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/24_can.obj, mass: 0.098, xy: [0.538, -0.091], yaw: 2.464, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.858, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.365}
method: ellipsoid
