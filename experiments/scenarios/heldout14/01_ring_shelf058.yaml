# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 01_ring_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/01_ring.stl, mass: 0.067, xy: [0.514, -0.199], yaw: 4.672, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.581, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.297}
method: ellipsoid
