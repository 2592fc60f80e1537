# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 25_ring_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/25_ring.obj, mass: 0.053, xy: [0.473, -0.183], yaw: 5.196, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.014, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.37}
method: ellipsoid
