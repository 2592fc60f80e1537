# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 21_prism3_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/21_prism3.stl, mass: 0.166, xy: [0.455, -0.031], yaw: 5.158, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.407, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.293}
method: ellipsoid
