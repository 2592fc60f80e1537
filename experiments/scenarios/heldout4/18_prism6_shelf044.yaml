# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 18_prism6_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/18_prism6.obj, mass: 0.385, xy: [0.549, -0.037], yaw: 0.799, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.445, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.324}
method: ellipsoid
