# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 23_box_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/23_box.obj, mass: 0.349, xy: [0.491, -0.209], yaw: 2.566, max_regions: 1}
environment: {kind: table, height: 0.813, distance: 0.353}
method: ellipsoid
