# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 28_box_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/28_box.stl, mass: 0.989, xy: [0.48, 0.011], yaw: 2.939, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.057, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.343}
method: ellipsoid
