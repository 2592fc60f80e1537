# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 19_box_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/19_box.obj, mass: 0.412, xy: [0.498, 0.066], yaw: 3.235, max_regions: 1}
environment: {kind: table, height: 0.618, distance: 0.319}
method: ellipsoid
