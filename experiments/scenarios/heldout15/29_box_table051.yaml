# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 29_box_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/29_box.stl, mass: 0.233, xy: [0.537, -0.274], yaw: 3.903, max_regions: 1}
environment: {kind: table, height: 0.506, distance: 0.342}
method: ellipsoid
