# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 10_box_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/10_box.stl, mass: 0.098, xy: [0.494, 0.037], yaw: 1.63, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.41, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.315}
method: ellipsoid
