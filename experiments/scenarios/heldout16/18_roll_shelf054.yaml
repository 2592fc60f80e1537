# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 18_roll_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/18_roll.obj, mass: 0.513, xy: [0.527, -0.028], yaw: 4.02, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.541, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.298}
method: ellipsoid
