# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 12_capsule_lying_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/12_capsule_lying.obj, mass: 0.031, xy: [0.513, -0.042], yaw: 0.56, max_regions: 1}
environment: {kind: table, height: 0.887, distance: 0.287}
method: ellipsoid
