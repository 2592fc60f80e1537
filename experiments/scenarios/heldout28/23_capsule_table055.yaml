# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 23_capsule_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/23_capsule.obj, mass: 0.057, xy: [0.445, -0.06], yaw: 5.028, max_regions: 1}
environment: {kind: table, height: 0.55, distance: 0.3}
method: ellipsoid
