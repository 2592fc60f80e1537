# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 07_capsule_lying_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/07_capsule_lying.stl, mass: 0.167, xy: [0.474, 0.147], yaw: 0.614, max_regions: 1}
environment: {kind: table, height: 0.951, distance: 0.332}
method: ellipsoid
