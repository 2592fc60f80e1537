# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 38_box_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/38_box.obj, mass: 0.119, xy: [0.524, 0.046], yaw: 4.19, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.46, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.326}
method: ellipsoid
