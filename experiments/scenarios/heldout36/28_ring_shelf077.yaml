# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 28_ring_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/28_ring.stl, mass: 0.089, xy: [0.465, -0.019], yaw: 2.441, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.772, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.34}
method: ellipsoid
