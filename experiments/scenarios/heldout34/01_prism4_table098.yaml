# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 01_prism4_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/01_prism4.obj, mass: 0.063, xy: [0.548, -0.024], yaw: 4.96, max_regions: 1}
environment: {kind: table, height: 0.975, distance: 0.308}
method: ellipsoid
