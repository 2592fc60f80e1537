# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 20_can_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/20_can.stl, mass: 0.497, xy: [0.504, -0.087], yaw: 3.642, max_regions: 1}
environment: {kind: table, height: 1.016, distance: 0.352}
method: ellipsoid
