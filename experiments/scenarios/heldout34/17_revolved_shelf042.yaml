# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 17_revolved_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/17_revolved.stl, mass: 0.28, xy: [0.405, -0.205], yaw: 1.984, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.418, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.308}
method: ellipsoid
