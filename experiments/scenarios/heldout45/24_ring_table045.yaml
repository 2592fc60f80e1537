# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 24_ring_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/24_ring.obj, mass: 0.079, xy: [0.522, -0.13], yaw: 1.909, max_regions: 1}
environment: {kind: table, height: 0.448, distance: 0.361}
method: ellipsoid
