# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 08_box_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/08_box.obj, mass: 0.127, xy: [0.452, -0.257], yaw: 3.067, max_regions: 1}
environment: {kind: table, height: 0.886, distance: 0.298}
method: ellipsoid
