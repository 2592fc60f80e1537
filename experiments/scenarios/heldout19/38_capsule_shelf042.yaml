# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 38_capsule_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/38_capsule.obj, mass: 0.049, xy: [0.411, 0.027], yaw: 4.615, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.421, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.35}
method: ellipsoid
