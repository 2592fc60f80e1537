# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 22_box_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/22_box.stl, mass: 0.284, xy: [0.426, 0.009], yaw: 5.688, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.065, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.289}
method: ellipsoid
