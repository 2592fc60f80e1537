# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 33_ring_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/33_ring.obj, mass: 0.129, xy: [0.537, -0.152], yaw: 0.86, max_regions: 1}
environment: {kind: table, height: 0.458, distance: 0.314}
method: ellipsoid
