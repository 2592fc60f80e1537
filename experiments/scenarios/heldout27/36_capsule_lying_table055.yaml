# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 36_capsule_lying_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/36_capsule_lying.obj, mass: 0.123, xy: [0.498, -0.012], yaw: 3.662, max_regions: 1}
environment: {kind: table, height: 0.553, distance: 0.324}
method: ellipsoid
