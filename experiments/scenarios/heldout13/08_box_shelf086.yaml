# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 08_box_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/08_box.stl, mass: 0.388, xy: [0.524, -0.118], yaw: 0.694, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.864, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.333}
method: ellipsoid
