# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 17_ellipsoid_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/17_ellipsoid.stl, mass: 0.137, xy: [0.426, -0.237], yaw: 3.57, max_regions: 1}
environment: {kind: table, height: 0.71, distance: 0.319}
method: ellipsoid
