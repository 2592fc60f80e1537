# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 07_ring_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/07_ring.obj, mass: 0.085, xy: [0.529, -0.013], yaw: 3.876, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.877, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.288}
method: ellipsoid
