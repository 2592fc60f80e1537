# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 11_capsule_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/11_capsule.stl, mass: 0.227, xy: [0.474, -0.293], yaw: 6.189, max_regions: 1}
environment: {kind: table, height: 0.527, distance: 0.345}
method: ellipsoid
