# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 10_box_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/10_box.obj, mass: 0.664, xy: [0.521, -0.051], yaw: 1.196, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.565, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.34}
method: ellipsoid
