# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 24_box_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/24_box.obj, mass: 0.292, xy: [0.472, -0.27], yaw: 1.588, max_regions: 1}
environment: {kind: table, height: 0.82, distance: 0.301}
method: ellipsoid
