# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 28_capsule_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/28_capsule.obj, mass: 0.202, xy: [0.451, -0.243], yaw: 5.101, max_regions: 1}
environment: {kind: table, height: 1.05, distance: 0.365}
method: ellipsoid
