# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 19_box_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/19_box.obj, mass: 0.451, xy: [0.496, -0.153], yaw: 0.845, max_regions: 1}
environment: {kind: table, height: 1.059, distance: 0.315}
method: ellipsoid
