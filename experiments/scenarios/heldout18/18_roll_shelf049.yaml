# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 18_roll_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/18_roll.obj, mass: 0.134, xy: [0.507, -0.07], yaw: 6.247, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.492, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.331}
method: ellipsoid
