# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 08_capsule_lying_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/08_capsule_lying.obj, mass: 0.036, xy: [0.516, -0.295], yaw: 3.707, max_regions: 1}
environment: {kind: table, height: 0.536, distance: 0.314}
method: ellipsoid
