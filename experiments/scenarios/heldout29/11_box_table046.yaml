# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 11_box_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/11_box.obj, mass: 0.08, xy: [0.521, -0.188], yaw: 6.108, max_regions: 1}
environment: {kind: table, height: 0.459, distance: 0.307}
method: ellipsoid
