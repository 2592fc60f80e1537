# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 23_box_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/23_box.obj, mass: 0.349, xy: [0.521, -0.126], yaw: 3.568, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.554, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.332}
method: ellipsoid
