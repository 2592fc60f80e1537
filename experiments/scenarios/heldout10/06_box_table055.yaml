# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 06_box_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/06_box.stl, mass: 0.247, xy: [0.484, -0.067], yaw: 0.4, max_regions: 1}
environment: {kind: table, height: 0.553, distance: 0.331}
method: ellipsoid
