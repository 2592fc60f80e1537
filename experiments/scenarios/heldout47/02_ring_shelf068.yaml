# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 02_ring_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/02_ring.obj, mass: 0.093, xy: [0.484, 0.114], yaw: 3.093, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.68, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.296}
method: ellipsoid
