# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 00_box_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/00_box.obj, mass: 0.49, xy: [0.416, -0.262], yaw: 2.987, max_regions: 1}
environment: {kind: table, height: 0.94, distance: 0.301}
method: ellipsoid
