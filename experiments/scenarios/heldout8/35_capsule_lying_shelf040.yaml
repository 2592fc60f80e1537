# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 35_capsule_lying_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/35_capsule_lying.stl, mass: 0.152, xy: [0.425, 0.047], yaw: 1.703, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.405, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.285}
method: ellipsoid
