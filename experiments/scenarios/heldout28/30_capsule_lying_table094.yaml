# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 30_capsule_lying_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/30_capsule_lying.obj, mass: 0.293, xy: [0.539, -0.275], yaw: 1.178, max_regions: 1}
environment: {kind: table, height: 0.943, distance: 0.345}
method: ellipsoid
