# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 16_can_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/16_can.obj, mass: 0.303, xy: [0.536, -0.044], yaw: 2.702, max_regions: 1}
environment: {kind: table, height: 0.574, distance: 0.298}
method: ellipsoid
