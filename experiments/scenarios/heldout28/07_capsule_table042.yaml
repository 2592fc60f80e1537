# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 07_capsule_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/07_capsule.stl, mass: 0.079, xy: [0.542, 0.059], yaw: 2.298, max_regions: 1}
environment: {kind: table, height: 0.415, distance: 0.306}
method: ellipsoid
