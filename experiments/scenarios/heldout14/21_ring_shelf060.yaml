# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 21_ring_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/21_ring.stl, mass: 0.033, xy: [0.476, 0.003], yaw: 3.334, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.597, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.291}
method: ellipsoid
