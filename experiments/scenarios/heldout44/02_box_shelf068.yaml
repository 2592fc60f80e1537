# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 02_box_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/02_box.stl, mass: 0.608, xy: [0.507, -0.155], yaw: 5.572, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.684, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.308}
method: ellipsoid
