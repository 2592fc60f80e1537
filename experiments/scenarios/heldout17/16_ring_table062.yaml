# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 16_ring_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/16_ring.obj, mass: 0.035, xy: [0.411, 0.103], yaw: 2.636, max_regions: 1}
environment: {kind: table, height: 0.62, distance: 0.291}
method: ellipsoid
