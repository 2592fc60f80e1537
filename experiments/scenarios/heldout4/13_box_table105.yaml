# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 13_box_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/13_box.stl, mass: 0.813, xy: [0.44, -0.129], yaw: 5.935, max_regions: 1}
environment: {kind: table, height: 1.047, distance: 0.305}
method: ellipsoid
