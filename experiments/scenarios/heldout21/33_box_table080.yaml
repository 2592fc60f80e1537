# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 33_box_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/33_box.obj, mass: 0.07, xy: [0.526, 0.063], yaw: 2.983, max_regions: 1}
environment: {kind: table, height: 0.798, distance: 0.332}
method: ellipsoid
