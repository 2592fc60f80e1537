# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 14_ring_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/14_ring.obj, mass: 0.142, xy: [0.441, 0.047], yaw: 5.715, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.966, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.283}
method: ellipsoid
