# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 36_ring_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/36_ring.stl, mass: 0.093, xy: [0.512, -0.121], yaw: 4.165, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.762, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.336}
method: ellipsoid
