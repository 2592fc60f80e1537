# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 35_box_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/35_box.stl, mass: 0.288, xy: [0.488, 0.087], yaw: 2.583, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.076, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.35}
method: ellipsoid
