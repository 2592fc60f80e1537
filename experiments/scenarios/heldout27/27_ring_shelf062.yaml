# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 27_ring_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/27_ring.stl, mass: 0.123, xy: [0.416, 0.096], yaw: 3.354, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.618, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.314}
method: ellipsoid
