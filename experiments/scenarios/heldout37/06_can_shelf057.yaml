# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 06_can_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/06_can.obj, mass: 0.408, xy: [0.431, 0.073], yaw: 3.782, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.573, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.304}
method: ellipsoid
