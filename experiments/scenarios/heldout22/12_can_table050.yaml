# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 12_can_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/12_can.obj, mass: 0.18, xy: [0.476, 0.095], yaw: 2.829, max_regions: 1}
environment: {kind: table, height: 0.497, distance: 0.366}
method: ellipsoid
