# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 32_prism4_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/32_prism4.stl, mass: 0.188, xy: [0.523, -0.111], yaw: 1.662, max_regions: 1}
environment: {kind: table, height: 0.625, distance: 0.3}
method: ellipsoid
