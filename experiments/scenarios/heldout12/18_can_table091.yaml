# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 18_can_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/18_can.obj, mass: 0.276, xy: [0.51, 0.105], yaw: 5.196, max_regions: 1}
environment: {kind: table, height: 0.911, distance: 0.283}
method: ellipsoid
