# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 39_box_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/39_box.stl, mass: 0.876, xy: [0.476, -0.169], yaw: 0.006, max_regions: 1}
environment: {kind: table, height: 0.939, distance: 0.314}
method: ellipsoid
