# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 30_capsule_lying_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/30_capsule_lying.obj, mass: 0.094, xy: [0.533, -0.085], yaw: 2.78, max_regions: 1}
environment: {kind: table, height: 1.077, distance: 0.369}
method: ellipsoid
