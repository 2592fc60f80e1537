# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 23_capsule_lying_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/23_capsule_lying.stl, mass: 0.104, xy: [0.48, 0.092], yaw: 4.943, max_regions: 1}
environment: {kind: table, height: 0.993, distance: 0.306}
method: ellipsoid
