# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 23_can_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/23_can.stl, mass: 0.416, xy: [0.518, -0.074], yaw: 3.363, max_regions: 1}
environment: {kind: table, height: 1.01, distance: 0.368}
method: ellipsoid
