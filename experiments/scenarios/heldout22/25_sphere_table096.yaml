# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 25_sphere_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/25_sphere.stl, mass: 0.26, xy: [0.51, -0.202], yaw: 1.696, max_regions: 1}
environment: {kind: table, height: 0.959, distance: 0.351}
method: ellipsoid
