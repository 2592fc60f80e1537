# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 01_box_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/01_box.stl, mass: 0.109, xy: [0.462, -0.066], yaw: 3.872, max_regions: 1}
environment: {kind: table, height: 0.991, distance: 0.316}
method: ellipsoid
