# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 14_capsule_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/14_capsule.stl, mass: 0.238, xy: [0.442, -0.19], yaw: 5.747, max_regions: 1}
environment: {kind: table, height: 0.433, distance: 0.336}
method: ellipsoid
