# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 23_can_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/23_can.obj, mass: 0.656, xy: [0.455, -0.18], yaw: 3.52, max_regions: 1}
environment: {kind: table, height: 0.69, distance: 0.294}
method: ellipsoid
