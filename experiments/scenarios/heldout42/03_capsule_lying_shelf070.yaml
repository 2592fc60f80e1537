# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 03_capsule_lying_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/03_capsule_lying.obj, mass: 0.153, xy: [0.512, 0.106], yaw: 2.096, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.697, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.351}
method: ellipsoid
