# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 29_can_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/29_can.stl, mass: 0.236, xy: [0.517, -0.198], yaw: 4.264, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.185, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.333}
method: ellipsoid
