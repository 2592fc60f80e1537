# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 07_ring_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/07_ring.stl, mass: 0.133, xy: [0.47, -0.094], yaw: 0.304, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.767, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.299}
method: ellipsoid
