# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 08_box_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/08_box.obj, mass: 0.216, xy: [0.542, 0.029], yaw: 1.666, max_regions: 1}
environment: {kind: table, height: 0.95, distance: 0.314}
method: ellipsoid
