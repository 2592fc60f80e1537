# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 35_capsule_lying_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/35_capsule_lying.stl, mass: 0.292, xy: [0.492, -0.108], yaw: 1.141, max_regions: 1}
environment: {kind: table, height: 0.795, distance: 0.34}
method: ellipsoid
