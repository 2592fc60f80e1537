# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 18_capsule_lying_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/18_capsule_lying.obj, mass: 0.065, xy: [0.439, 0.026], yaw: 0.536, max_regions: 1}
environment: {kind: table, height: 0.82, distance: 0.303}
method: ellipsoid
