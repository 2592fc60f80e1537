# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 21_sphere_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/21_sphere.stl, mass: 0.157, xy: [0.489, 0.117], yaw: 5.41, max_regions: 1}
environment: {kind: table, height: 0.989, distance: 0.328}
method: ellipsoid
