# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 02_can_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/02_can.obj, mass: 0.31, xy: [0.49, -0.03], yaw: 5.007, max_regions: 1}
environment: {kind: table, height: 0.764, distance: 0.323}
method: ellipsoid
