# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 07_ring_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/07_ring.obj, mass: 0.044, xy: [0.481, -0.148], yaw: 4.018, max_regions: 1}
environment: {kind: table, height: 1.049, distance: 0.345}
method: ellipsoid
