# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 01_ring_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/01_ring.stl, mass: 0.101, xy: [0.478, -0.117], yaw: 2.937, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.814, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.375}
method: ellipsoid
