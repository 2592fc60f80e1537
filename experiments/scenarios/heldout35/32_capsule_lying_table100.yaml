# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 32_capsule_lying_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/32_capsule_lying.obj, mass: 0.16, xy: [0.52, -0.052], yaw: 2.239, max_regions: 1}
environment: {kind: table, height: 0.997, distance: 0.359}
method: ellipsoid
