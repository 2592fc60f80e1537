# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 03_box_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/03_box.obj, mass: 0.112, xy: [0.512, -0.115], yaw: 1.843, max_regions: 1}
environment: {kind: table, height: 0.909, distance: 0.305}
method: ellipsoid
