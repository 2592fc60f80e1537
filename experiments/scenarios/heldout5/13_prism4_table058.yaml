# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 13_prism4_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/13_prism4.obj, mass: 0.063, xy: [0.473, -0.08], yaw: 0.157, max_regions: 1}
environment: {kind: table, height: 0.576, distance: 0.289}
method: ellipsoid
