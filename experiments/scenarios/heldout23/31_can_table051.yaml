# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 31_can_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/31_can.stl, mass: 0.261, xy: [0.423, -0.239], yaw: 1.351, max_regions: 1}
environment: {kind: table, height: 0.514, distance: 0.296}
method: ellipsoid
