# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 24_box_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/24_box.obj, mass: 1.041, xy: [0.518, 0.015], yaw: 4.159, max_regions: 1}
environment: {kind: table, height: 1.064, distance: 0.377}
method: ellipsoid
