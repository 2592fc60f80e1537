# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 02_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/02_can.obj, mass: 0.216, xy: [0.453, -0.252], yaw: 2.158, max_regions: 1}
environment: {kind: table, height: 0.482, distance: 0.349}
method: ellipsoid
