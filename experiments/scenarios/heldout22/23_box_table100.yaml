# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 23_box_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/23_box.stl, mass: 0.149, xy: [0.549, 0.048], yaw: 4.656, max_regions: 1}
environment: {kind: table, height: 1.005, distance: 0.339}
method: ellipsoid
