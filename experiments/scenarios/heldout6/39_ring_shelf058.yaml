# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 39_ring_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/39_ring.obj, mass: 0.03, xy: [0.478, -0.009], yaw: 5.203, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.585, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.327}
method: ellipsoid
