# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 10_can_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/10_can.stl, mass: 0.246, xy: [0.473, -0.243], yaw: 3.129, max_regions: 1}
environment: {kind: table, height: 0.785, distance: 0.33}
method: ellipsoid
