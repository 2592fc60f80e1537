# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 21_capsule_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/21_capsule.stl, mass: 0.386, xy: [0.445, -0.292], yaw: 1.051, max_regions: 1}
environment: {kind: table, height: 1.017, distance: 0.365}
method: ellipsoid
