# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 24_capsule_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/24_capsule.obj, mass: 0.079, xy: [0.532, 0.137], yaw: 0.816, max_regions: 1}
environment: {kind: table, height: 0.681, distance: 0.338}
method: ellipsoid
