# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 18_capsule_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/18_capsule.stl, mass: 0.198, xy: [0.456, -0.263], yaw: 0.843, max_regions: 1}
environment: {kind: table, height: 0.801, distance: 0.305}
method: ellipsoid
