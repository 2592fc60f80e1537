# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 27_capsule_lying_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/27_capsule_lying.obj, mass: 0.077, xy: [0.512, -0.105], yaw: 1.088, max_regions: 1}
environment: {kind: table, height: 0.614, distance: 0.341}
method: ellipsoid
