# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 27_box_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/27_box.obj, mass: 0.202, xy: [0.543, -0.163], yaw: 0.905, max_regions: 1}
environment: {kind: table, height: 1.09, distance: 0.362}
method: ellipsoid
