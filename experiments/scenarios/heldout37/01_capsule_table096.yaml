# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 01_capsule_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/01_capsule.stl, mass: 0.252, xy: [0.536, -0.144], yaw: 4.628, max_regions: 1}
environment: {kind: table, height: 0.964, distance: 0.29}
method: ellipsoid
