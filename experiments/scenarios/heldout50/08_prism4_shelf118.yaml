# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 08_prism4_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/08_prism4.obj, mass: 0.068, xy: [0.521, -0.131], yaw: 5.046, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.181, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.324}
method: ellipsoid
