# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 03_prism8_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/03_prism8.obj, mass: 0.455, xy: [0.498, -0.039], yaw: 1.166, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.53, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.37}
method: ellipsoid
