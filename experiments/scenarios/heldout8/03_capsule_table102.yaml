# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 03_capsule_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/03_capsule.stl, mass: 0.186, xy: [0.534, 0.042], yaw: 1.172, max_regions: 1}
environment: {kind: table, height: 1.021, distance: 0.323}
method: ellipsoid
