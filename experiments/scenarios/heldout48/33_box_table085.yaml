# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 33_box_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/33_box.stl, mass: 0.08, xy: [0.488, -0.087], yaw: 2.177, max_regions: 1}
environment: {kind: table, height: 0.849, distance: 0.321}
method: ellipsoid
