# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 14_box_shelf109
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/14_box.stl, mass: 0.54, xy: [0.519, 0.08], yaw: 1.446, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.093, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.306}
method: ellipsoid
