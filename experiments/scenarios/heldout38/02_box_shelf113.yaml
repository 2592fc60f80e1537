# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 02_box_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/02_box.stl, mass: 0.104, xy: [0.535, -0.066], yaw: 0.809, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.132, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.343}
method: ellipsoid
