# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 37_capsule_lying_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/37_capsule_lying.stl, mass: 0.106, xy: [0.454, 0.142], yaw: 5.937, max_regions: 1}
environment: {kind: table, height: 0.905, distance: 0.32}
method: ellipsoid
