# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 32_capsule_lying_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/32_capsule_lying.obj, mass: 0.082, xy: [0.513, 0.116], yaw: 0.363, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.407, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.379}
method: ellipsoid
