# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 27_capsule_lying_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/27_capsule_lying.obj, mass: 0.644, xy: [0.455, 0.132], yaw: 5.829, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.967, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.286}
method: ellipsoid
