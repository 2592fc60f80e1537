# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 28_box_shelf048
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/28_box.obj, mass: 0.203, xy: [0.533, -0.133], yaw: 4.561, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.478, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.346}
method: ellipsoid
