# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 25_capsule_lying_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/25_capsule_lying.stl, mass: 0.127, xy: [0.485, -0.071], yaw: 0.873, max_regions: 1}
environment: {kind: table, height: 0.745, distance: 0.36}
method: ellipsoid
