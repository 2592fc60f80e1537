# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 18_ring_shelf069
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/18_ring.stl, mass: 0.102, xy: [0.471, 0.106], yaw: 4.763, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.69, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.328}
method: ellipsoid
