# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 11_ring_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/11_ring.obj, mass: 0.146, xy: [0.443, -0.248], yaw: 4.193, max_regions: 1}
environment: {kind: table, height: 0.419, distance: 0.328}
method: ellipsoid
