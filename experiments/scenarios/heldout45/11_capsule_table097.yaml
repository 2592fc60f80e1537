# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 11_capsule_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/11_capsule.obj, mass: 0.23, xy: [0.538, -0.057], yaw: 0.699, max_regions: 1}
environment: {kind: table, height: 0.967, distance: 0.375}
method: ellipsoid
