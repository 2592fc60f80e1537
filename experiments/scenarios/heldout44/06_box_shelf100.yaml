# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 06_box_shelf100
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/06_box.stl, mass: 0.251, xy: [0.459, 0.082], yaw: 3.918, max_regions: 1}
environment: {kind: fridge, shelf_height: 1, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.285}
method: ellipsoid
