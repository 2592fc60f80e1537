# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 22_ring_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/22_ring.stl, mass: 0.059, xy: [0.414, -0.144], yaw: 3.149, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.962, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.295}
method: ellipsoid
