# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 36_can_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/36_can.stl, mass: 0.324, xy: [0.527, -0.288], yaw: 3.281, max_regions: 1}
environment: {kind: table, height: 0.73, distance: 0.293}
method: ellipsoid
