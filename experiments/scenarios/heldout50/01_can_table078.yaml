# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 01_can_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/01_can.obj, mass: 0.06, xy: [0.524, -0.206], yaw: 3.17, max_regions: 1}
environment: {kind: table, height: 0.782, distance: 0.298}
method: ellipsoid
