# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 39_box_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/39_box.obj, mass: 0.485, xy: [0.444, -0.298], yaw: 4.236, max_regions: 1}
environment: {kind: table, height: 0.968, distance: 0.324}
method: ellipsoid
