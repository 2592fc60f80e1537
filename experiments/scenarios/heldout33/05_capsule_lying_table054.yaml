# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 05_capsule_lying_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/05_capsule_lying.obj, mass: 0.121, xy: [0.439, -0.239], yaw: 1.22, max_regions: 1}
environment: {kind: table, height: 0.544, distance: 0.297}
method: ellipsoid
