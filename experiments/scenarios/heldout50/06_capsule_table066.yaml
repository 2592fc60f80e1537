# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 06_capsule_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/06_capsule.obj, mass: 0.068, xy: [0.482, -0.158], yaw: 0.2, max_regions: 1}
environment: {kind: table, height: 0.663, distance: 0.369}
method: ellipsoid
