# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 35_capsule_lying_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/35_capsule_lying.stl, mass: 0.059, xy: [0.462, -0.083], yaw: 3.136, max_regions: 1}
environment: {kind: table, height: 0.699, distance: 0.342}
method: ellipsoid
