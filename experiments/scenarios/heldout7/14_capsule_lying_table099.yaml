# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 14_capsule_lying_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/14_capsule_lying.stl, mass: 0.141, xy: [0.541, -0.202], yaw: 0.334, max_regions: 1}
environment: {kind: table, height: 0.994, distance: 0.355}
method: ellipsoid
