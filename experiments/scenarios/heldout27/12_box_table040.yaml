# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 12_box_table040
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/12_box.obj, mass: 0.09, xy: [0.499, 0.09], yaw: 2.107, max_regions: 1}
environment: {kind: table, height: 0.405, distance: 0.32}
method: ellipsoid
