# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 38_capsule_lying_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/38_capsule_lying.obj, mass: 0.275, xy: [0.507, 0.055], yaw: 4.522, max_regions: 1}
environment: {kind: table, height: 1.001, distance: 0.347}
method: ellipsoid
