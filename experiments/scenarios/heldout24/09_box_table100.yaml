# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 09_box_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/09_box.stl, mass: 0.13, xy: [0.521, -0.127], yaw: 3.384, max_regions: 1}
environment: {kind: table, height: 1, distance: 0.334}
method: ellipsoid
