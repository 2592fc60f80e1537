# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 00_ring_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/00_ring.stl, mass: 0.093, xy: [0.448, -0.056], yaw: 3.778, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.937, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.326}
method: ellipsoid
