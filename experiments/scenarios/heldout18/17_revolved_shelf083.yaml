# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 17_revolved_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/17_revolved.stl, mass: 0.237, xy: [0.519, 0.129], yaw: 1.889, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.832, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.368}
method: ellipsoid
