# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 05_box_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/05_box.obj, mass: 0.463, xy: [0.466, -0.044], yaw: 6.279, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.044, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.343}
method: ellipsoid
