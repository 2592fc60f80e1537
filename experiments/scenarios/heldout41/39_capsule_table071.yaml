# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 39_capsule_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/39_capsule.obj, mass: 0.534, xy: [0.51, -0.033], yaw: 5.779, max_regions: 1}
environment: {kind: table, height: 0.711, distance: 0.287}
method: ellipsoid
