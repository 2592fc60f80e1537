# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 28_ring_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/28_ring.obj, mass: 0.113, xy: [0.45, -0.124], yaw: 5.859, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.117, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.316}
method: ellipsoid
