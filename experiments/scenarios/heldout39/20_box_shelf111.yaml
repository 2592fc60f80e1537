# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 20_box_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/20_box.stl, mass: 0.081, xy: [0.401, -0.055], yaw: 5.843, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.108, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.307}
method: ellipsoid
