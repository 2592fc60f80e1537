# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 23_prism7_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/23_prism7.stl, mass: 0.066, xy: [0.535, -0.091], yaw: 1.747, max_regions: 1}
environment: {kind: table, height: 0.469, distance: 0.366}
method: ellipsoid
