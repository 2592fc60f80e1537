# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 32_box_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/32_box.obj, mass: 0.301, xy: [0.53, 0.011], yaw: 5.307, max_regions: 1}
environment: {kind: table, height: 0.902, distance: 0.364}
method: ellipsoid
