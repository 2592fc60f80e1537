# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 34_ring_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/34_ring.stl, mass: 0.056, xy: [0.54, 0.043], yaw: 3.142, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.521, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.333}
method: ellipsoid
