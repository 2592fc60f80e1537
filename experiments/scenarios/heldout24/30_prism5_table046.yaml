# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 30_prism5_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/30_prism5.obj, mass: 0.299, xy: [0.513, 0.139], yaw: 2.399, max_regions: 1}
environment: {kind: table, height: 0.456, distance: 0.345}
method: ellipsoid
