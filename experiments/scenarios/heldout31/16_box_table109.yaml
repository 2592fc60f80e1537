# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 16_box_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/16_box.obj, mass: 0.09, xy: [0.513, -0.209], yaw: 3.572, max_regions: 1}
environment: {kind: table, height: 1.089, distance: 0.324}
method: ellipsoid
