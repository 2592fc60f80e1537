# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 18_capsule_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/18_capsule.obj, mass: 0.136, xy: [0.503, -0.259], yaw: 1.265, max_regions: 1}
environment: {kind: table, height: 0.956, distance: 0.327}
method: ellipsoid
