# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 05_box_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/05_box.stl, mass: 0.26, xy: [0.51, 0.137], yaw: 4.205, max_regions: 1}
environment: {kind: table, height: 0.447, distance: 0.328}
method: ellipsoid
