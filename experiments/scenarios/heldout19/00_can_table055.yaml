# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 00_can_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/00_can.stl, mass: 0.339, xy: [0.471, -0.113], yaw: 2.194, max_regions: 1}
environment: {kind: table, height: 0.553, distance: 0.352}
method: ellipsoid
