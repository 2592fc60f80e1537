# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 29_box_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/29_box.stl, mass: 0.611, xy: [0.506, -0.248], yaw: 5.168, max_regions: 1}
environment: {kind: table, height: 0.909, distance: 0.375}
method: ellipsoid
