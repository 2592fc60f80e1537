# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 21_can_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/21_can.obj, mass: 0.657, xy: [0.483, 0.078], yaw: 1.031, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.537, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.304}
method: ellipsoid
