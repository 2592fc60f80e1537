# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 16_box_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/16_box.obj, mass: 0.184, xy: [0.453, -0.048], yaw: 4.407, max_regions: 1}
environment: {kind: table, height: 0.892, distance: 0.339}
method: ellipsoid
