# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 08_prism4_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/08_prism4.stl, mass: 0.112, xy: [0.486, 0.128], yaw: 3.162, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.931, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.297}
method: ellipsoid
