# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 34_can_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/34_can.stl, mass: 0.231, xy: [0.497, -0.221], yaw: 2.244, max_regions: 1}
environment: {kind: table, height: 1.006, distance: 0.286}
method: ellipsoid
