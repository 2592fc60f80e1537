# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 31_can_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/31_can.stl, mass: 0.243, xy: [0.523, 0.01], yaw: 0.899, max_regions: 1}
environment: {kind: table, height: 0.62, distance: 0.325}
method: ellipsoid
