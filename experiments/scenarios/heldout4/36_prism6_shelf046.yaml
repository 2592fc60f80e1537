# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 36_prism6_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/36_prism6.stl, mass: 0.969, xy: [0.457, -0.046], yaw: 4.3, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.457, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.366}
method: ellipsoid
