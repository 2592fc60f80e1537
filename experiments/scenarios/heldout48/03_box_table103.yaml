# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 03_box_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/03_box.stl, mass: 0.377, xy: [0.516, 0.077], yaw: 4.144, max_regions: 1}
environment: {kind: table, height: 1.033, distance: 0.352}
method: ellipsoid
