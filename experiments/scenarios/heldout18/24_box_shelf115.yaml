# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 24_box_shelf115
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/24_box.obj, mass: 0.734, xy: [0.533, -0.094], yaw: 0.835, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.151, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.293}
method: ellipsoid
