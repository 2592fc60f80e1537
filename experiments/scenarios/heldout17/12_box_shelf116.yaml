# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 12_box_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/12_box.stl, mass: 0.047, xy: [0.527, -0.054], yaw: 2.533, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.156, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.349}
method: ellipsoid
