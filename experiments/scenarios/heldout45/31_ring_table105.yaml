# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 31_ring_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/31_ring.obj, mass: 0.068, xy: [0.515, -0.138], yaw: 5.647, max_regions: 1}
environment: {kind: table, height: 1.048, distance: 0.345}
method: ellipsoid
