# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 05_capsule_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/05_capsule.stl, mass: 0.308, xy: [0.538, 0.115], yaw: 4.604, max_regions: 1}
environment: {kind: table, height: 0.764, distance: 0.305}
method: ellipsoid
