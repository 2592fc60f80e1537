# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 10_box_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/10_box.obj, mass: 0.039, xy: [0.506, 0.1], yaw: 4.091, max_regions: 1}
environment: {kind: table, height: 0.786, distance: 0.323}
method: ellipsoid
