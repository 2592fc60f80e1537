# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 20_box_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/20_box.stl, mass: 0.181, xy: [0.47, 0.063], yaw: 3.08, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.702, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.359}
method: ellipsoid
