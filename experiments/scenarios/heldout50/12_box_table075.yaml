# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 12_box_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/12_box.stl, mass: 0.197, xy: [0.453, -0.052], yaw: 1.69, max_regions: 1}
environment: {kind: table, height: 0.753, distance: 0.284}
method: ellipsoid
