# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 24_ring_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/24_ring.stl, mass: 0.06, xy: [0.4, -0.078], yaw: 2.957, max_regions: 1}
environment: {kind: table, height: 0.78, distance: 0.288}
method: ellipsoid
