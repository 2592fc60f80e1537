# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 24_ring_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/24_ring.obj, mass: 0.051, xy: [0.488, -0.155], yaw: 5.327, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.895, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.345}
method: ellipsoid
