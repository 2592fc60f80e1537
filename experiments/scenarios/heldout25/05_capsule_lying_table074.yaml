# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 05_capsule_lying_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/05_capsule_lying.obj, mass: 0.532, xy: [0.51, -0.237], yaw: 0.578, max_regions: 1}
environment: {kind: table, height: 0.742, distance: 0.358}
method: ellipsoid
