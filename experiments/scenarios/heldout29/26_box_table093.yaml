# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 26_box_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/26_box.stl, mass: 0.265, xy: [0.507, -0.079], yaw: 1.058, max_regions: 1}
environment: {kind: table, height: 0.927, distance: 0.377}
method: ellipsoid
