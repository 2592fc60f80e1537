# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 09_can_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/09_can.stl, mass: 0.183, xy: [0.54, 0.025], yaw: 4.992, max_regions: 1}
environment: {kind: table, height: 0.884, distance: 0.282}
method: ellipsoid
