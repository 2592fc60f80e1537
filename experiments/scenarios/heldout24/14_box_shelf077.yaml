# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 14_box_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/14_box.stl, mass: 0.872, xy: [0.481, -0.01], yaw: 6.158, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.77, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.3}
method: ellipsoid
