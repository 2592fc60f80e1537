# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 05_box_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/05_box.obj, mass: 0.182, xy: [0.499, -0.115], yaw: 0.169, max_regions: 1}
environment: {kind: table, height: 0.485, distance: 0.351}
method: ellipsoid
