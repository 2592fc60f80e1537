# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 10_box_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/10_box.stl, mass: 0.413, xy: [0.521, -0.079], yaw: 1.798, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.132, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.3}
method: ellipsoid
