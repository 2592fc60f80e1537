# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 23_prism6_shelf107
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/23_prism6.stl, mass: 0.182, xy: [0.47, -0.097], yaw: 2.738, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.072, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.289}
method: ellipsoid
