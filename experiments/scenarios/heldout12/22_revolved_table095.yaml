# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 22_revolved_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/22_revolved.obj, mass: 0.301, xy: [0.485, 0.04], yaw: 6.129, max_regions: 3}
environment: {kind: table, height: 0.949, distance: 0.357}
method: ellipsoid
