# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 28_capsule_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/28_capsule.obj, mass: 0.208, xy: [0.492, -0.126], yaw: 2.81, max_regions: 1}
environment: {kind: table, height: 0.541, distance: 0.311}
method: ellipsoid
