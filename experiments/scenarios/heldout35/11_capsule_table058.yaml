# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 11_capsule_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/11_capsule.stl, mass: 0.124, xy: [0.49, -0.141], yaw: 3.913, max_regions: 1}
environment: {kind: table, height: 0.577, distance: 0.356}
method: ellipsoid
