# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 25_can_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/25_can.stl, mass: 0.785, xy: [0.535, 0.036], yaw: 1.918, max_regions: 1}
environment: {kind: table, height: 0.759, distance: 0.313}
method: ellipsoid
