# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 12_box_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/12_box.stl, mass: 0.629, xy: [0.41, -0.081], yaw: 1.491, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.527, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.288}
method: ellipsoid
