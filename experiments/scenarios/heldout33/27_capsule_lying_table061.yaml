# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 27_capsule_lying_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/27_capsule_lying.obj, mass: 0.193, xy: [0.524, 0.046], yaw: 0.899, max_regions: 1}
environment: {kind: table, height: 0.613, distance: 0.298}
method: ellipsoid
