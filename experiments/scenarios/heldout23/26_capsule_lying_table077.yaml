# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 26_capsule_lying_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/26_capsule_lying.obj, mass: 0.566, xy: [0.461, -0.264], yaw: 4.066, max_regions: 1}
environment: {kind: table, height: 0.77, distance: 0.293}
method: ellipsoid
