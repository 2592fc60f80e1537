# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 02_ring_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/02_ring.obj, mass: 0.086, xy: [0.483, -0.203], yaw: 4.845, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.938, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.332}
method: ellipsoid
