# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 27_ring_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/27_ring.obj, mass: 0.045, xy: [0.472, 0.041], yaw: 3.574, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.012, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.288}
method: ellipsoid
