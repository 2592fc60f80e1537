# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 30_capsule_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/30_capsule.obj, mass: 0.352, xy: [0.524, -0.112], yaw: 4.615, max_regions: 1}
environment: {kind: table, height: 0.671, distance: 0.336}
method: ellipsoid
