# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 38_ring_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/38_ring.stl, mass: 0.039, xy: [0.506, -0.076], yaw: 3.358, max_regions: 1}
environment: {kind: table, height: 0.606, distance: 0.311}
method: ellipsoid
