# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 34_ring_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/34_ring.obj, mass: 0.03, xy: [0.496, -0.124], yaw: 4.712, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.969, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.376}
method: ellipsoid
