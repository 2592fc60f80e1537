# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 24_can_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/24_can.stl, mass: 0.42, xy: [0.47, 0.077], yaw: 3.96, max_regions: 1}
environment: {kind: table, height: 0.69, distance: 0.3}
method: ellipsoid
