# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 04_box_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/04_box.stl, mass: 0.187, xy: [0.426, -0.054], yaw: 5.985, max_regions: 1}
environment: {kind: table, height: 0.785, distance: 0.285}
method: ellipsoid
