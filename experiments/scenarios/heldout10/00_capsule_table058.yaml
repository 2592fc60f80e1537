# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 00_capsule_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/00_capsule.stl, mass: 0.401, xy: [0.468, -0.089], yaw: 5.828, max_regions: 1}
environment: {kind: table, height: 0.581, distance: 0.322}
method: ellipsoid
