# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 37_can_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/37_can.stl, mass: 0.158, xy: [0.473, 0.093], yaw: 0.662, max_regions: 1}
environment: {kind: table, height: 0.608, distance: 0.309}
method: ellipsoid
