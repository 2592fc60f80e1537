# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 16_sphere_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/16_sphere.stl, mass: 0.467, xy: [0.406, -0.055], yaw: 0.409, max_regions: 1}
environment: {kind: table, height: 0.88, distance: 0.284}
method: ellipsoid
