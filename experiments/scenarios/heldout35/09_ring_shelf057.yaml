# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 09_ring_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/09_ring.stl, mass: 0.048, xy: [0.496, -0.116], yaw: 1.883, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.572, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.315}
method: ellipsoid
