# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 25_capsule_lying_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/25_capsule_lying.obj, mass: 0.083, xy: [0.485, -0.062], yaw: 5.414, max_regions: 1}
environment: {kind: table, height: 0.981, distance: 0.332}
method: ellipsoid
