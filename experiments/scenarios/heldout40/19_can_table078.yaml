# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 19_can_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/19_can.stl, mass: 0.108, xy: [0.515, -0.297], yaw: 2.411, max_regions: 1}
environment: {kind: table, height: 0.784, distance: 0.359}
method: ellipsoid
