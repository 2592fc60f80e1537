# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 23_revolved_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/23_revolved.stl, mass: 0.317, xy: [0.469, -0.137], yaw: 0.264, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.064, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.305}
method: ellipsoid
