# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 20_capsule_lying_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/20_capsule_lying.obj, mass: 0.202, xy: [0.515, -0.176], yaw: 1.909, max_regions: 1}
environment: {kind: table, height: 0.42, distance: 0.297}
method: ellipsoid
