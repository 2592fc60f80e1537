# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 22_ring_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/22_ring.stl, mass: 0.034, xy: [0.448, -0.129], yaw: 1.753, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.196, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.341}
method: ellipsoid
