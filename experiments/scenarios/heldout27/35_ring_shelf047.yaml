# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 35_ring_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/35_ring.obj, mass: 0.035, xy: [0.531, -0.124], yaw: 3.052, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.467, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.377}
method: ellipsoid
