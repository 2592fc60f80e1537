# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 07_box_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/07_box.stl, mass: 0.448, xy: [0.514, -0.036], yaw: 1.444, max_regions: 1}
environment: {kind: table, height: 0.635, distance: 0.349}
method: ellipsoid
