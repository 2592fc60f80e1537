# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 37_capsule_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/37_capsule.stl, mass: 0.333, xy: [0.548, -0.011], yaw: 3.569, max_regions: 1}
environment: {kind: table, height: 0.516, distance: 0.324}
method: ellipsoid
