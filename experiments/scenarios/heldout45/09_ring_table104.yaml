# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 09_ring_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/09_ring.obj, mass: 0.079, xy: [0.478, -0.095], yaw: 4.188, max_regions: 1}
environment: {kind: table, height: 1.036, distance: 0.366}
method: ellipsoid
