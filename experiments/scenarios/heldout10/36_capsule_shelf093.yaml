# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 36_capsule_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/36_capsule.obj, mass: 0.201, xy: [0.534, 0.091], yaw: 3.862, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.927, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.29}
method: ellipsoid
