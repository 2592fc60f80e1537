# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 20_ring_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/20_ring.obj, mass: 0.097, xy: [0.43, -0.255], yaw: 0.509, max_regions: 1}
environment: {kind: table, height: 0.624, distance: 0.33}
method: ellipsoid
