# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 34_can_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/34_can.obj, mass: 0.153, xy: [0.492, -0.145], yaw: 6.057, max_regions: 1}
environment: {kind: table, height: 0.806, distance: 0.335}
method: ellipsoid
