# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 13_revolved_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/13_revolved.obj, mass: 0.145, xy: [0.456, -0.255], yaw: 5.991, max_regions: 3}
environment: {kind: table, height: 0.706, distance: 0.367}
method: ellipsoid
