# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 00_box_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/00_box.obj, mass: 0.456, xy: [0.479, -0.122], yaw: 2.554, max_regions: 1}
environment: {kind: table, height: 0.869, distance: 0.32}
method: ellipsoid
