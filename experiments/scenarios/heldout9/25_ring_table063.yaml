# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 25_ring_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/25_ring.obj, mass: 0.134, xy: [0.548, -0.066], yaw: 5.395, max_regions: 1}
environment: {kind: table, height: 0.627, distance: 0.367}
method: ellipsoid
