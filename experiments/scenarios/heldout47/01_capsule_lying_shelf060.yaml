# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 01_capsule_lying_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/01_capsule_lying.obj, mass: 0.745, xy: [0.457, -0.142], yaw: 2.346, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.602, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.285}
method: ellipsoid
