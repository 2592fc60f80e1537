# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 16_capsule_lying_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/16_capsule_lying.obj, mass: 0.097, xy: [0.477, -0.089], yaw: 4.315, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.541, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.288}
method: ellipsoid
