# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 27_box_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/27_box.obj, mass: 0.462, xy: [0.437, -0.137], yaw: 2.692, max_regions: 1}
environment: {kind: table, height: 0.857, distance: 0.313}
method: ellipsoid
