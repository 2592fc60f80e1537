# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 23_box_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/23_box.stl, mass: 0.407, xy: [0.434, -0.088], yaw: 1.695, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.582, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.326}
method: ellipsoid
