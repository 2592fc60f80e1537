# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 01_ring_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/01_ring.obj, mass: 0.03, xy: [0.545, -0.129], yaw: 4.414, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.549, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.29}
method: ellipsoid
