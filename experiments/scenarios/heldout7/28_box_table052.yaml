# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 28_box_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/28_box.stl, mass: 0.317, xy: [0.438, 0.114], yaw: 5.859, max_regions: 1}
environment: {kind: table, height: 0.516, distance: 0.289}
method: ellipsoid
