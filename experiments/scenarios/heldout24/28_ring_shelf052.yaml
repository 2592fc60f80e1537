# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 28_ring_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/28_ring.obj, mass: 0.053, xy: [0.545, -0.001], yaw: 3.18, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.522, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.289}
method: ellipsoid
