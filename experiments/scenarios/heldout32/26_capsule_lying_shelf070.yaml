# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 26_capsule_lying_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/26_capsule_lying.stl, mass: 0.129, xy: [0.487, -0.058], yaw: 2.253, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.704, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.327}
method: ellipsoid
