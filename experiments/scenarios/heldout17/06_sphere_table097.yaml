# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 06_sphere_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/06_sphere.stl, mass: 0.084, xy: [0.504, -0.168], yaw: 4.804, max_regions: 1}
environment: {kind: table, height: 0.972, distance: 0.314}
method: ellipsoid
