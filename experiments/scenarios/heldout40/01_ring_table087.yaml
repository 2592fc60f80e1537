# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 01_ring_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/01_ring.obj, mass: 0.048, xy: [0.463, 0.064], yaw: 6.085, max_regions: 1}
environment: {kind: table, height: 0.867, distance: 0.284}
method: ellipsoid
