# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 34_can_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/34_can.obj, mass: 0.317, xy: [0.548, 0.101], yaw: 3.769, max_regions: 1}
environment: {kind: table, height: 1.008, distance: 0.373}
method: ellipsoid
