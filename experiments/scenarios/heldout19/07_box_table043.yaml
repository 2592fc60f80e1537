# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 07_box_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/07_box.obj, mass: 0.397, xy: [0.446, 0.048], yaw: 2.841, max_regions: 1}
environment: {kind: table, height: 0.432, distance: 0.322}
method: ellipsoid
