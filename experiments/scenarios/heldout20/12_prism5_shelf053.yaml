# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 12_prism5_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/12_prism5.obj, mass: 0.127, xy: [0.416, -0.06], yaw: 4.406, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.534, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.317}
method: ellipsoid
