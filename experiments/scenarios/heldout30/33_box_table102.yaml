# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 33_box_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/33_box.stl, mass: 0.258, xy: [0.453, 0.118], yaw: 2.184, max_regions: 1}
environment: {kind: table, height: 1.022, distance: 0.301}
method: ellipsoid
