# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 36_capsule_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/36_capsule.stl, mass: 0.494, xy: [0.541, 0.115], yaw: 2.141, max_regions: 1}
environment: {kind: table, height: 0.776, distance: 0.349}
method: ellipsoid
