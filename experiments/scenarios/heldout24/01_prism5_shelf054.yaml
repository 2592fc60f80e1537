# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 01_prism5_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/01_prism5.obj, mass: 0.11, xy: [0.446, -0.139], yaw: 0.232, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.542, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.371}
method: ellipsoid
