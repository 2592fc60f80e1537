# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 07_capsule_lying_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/07_capsule_lying.obj, mass: 0.114, xy: [0.477, 0.048], yaw: 5.965, max_regions: 1}
environment: {kind: table, height: 1.064, distance: 0.3}
method: ellipsoid
