# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 31_can_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/31_can.obj, mass: 0.573, xy: [0.491, 0.107], yaw: 1.169, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.041, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.319}
method: ellipsoid
