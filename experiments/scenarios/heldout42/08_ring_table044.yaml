# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 08_ring_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/08_ring.stl, mass: 0.053, xy: [0.466, 0.145], yaw: 5.217, max_regions: 1}
environment: {kind: table, height: 0.441, distance: 0.38}
method: ellipsoid
