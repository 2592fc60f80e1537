# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 28_can_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/28_can.obj, mass: 0.631, xy: [0.492, -0.145], yaw: 0.111, max_regions: 1}
environment: {kind: table, height: 0.627, distance: 0.333}
method: ellipsoid
