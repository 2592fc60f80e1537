# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 28_sphere_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/28_sphere.stl, mass: 0.071, xy: [0.518, -0.21], yaw: 6.043, max_regions: 1}
environment: {kind: table, height: 1.093, distance: 0.328}
method: ellipsoid
