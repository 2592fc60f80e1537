# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 33_can_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/33_can.stl, mass: 0.102, xy: [0.535, -0.195], yaw: 2.168, max_regions: 1}
environment: {kind: table, height: 0.488, distance: 0.283}
method: ellipsoid
