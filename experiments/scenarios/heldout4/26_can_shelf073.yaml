# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 26_can_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/26_can.stl, mass: 0.675, xy: [0.525, 0.037], yaw: 0.019, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.732, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.314}
method: ellipsoid
