# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 27_can_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/27_can.obj, mass: 0.508, xy: [0.501, -0.176], yaw: 3.061, max_regions: 1}
environment: {kind: table, height: 0.932, distance: 0.329}
method: ellipsoid
