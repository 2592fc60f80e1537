# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 20_ring_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/20_ring.obj, mass: 0.036, xy: [0.505, -0.281], yaw: 4.654, max_regions: 1}
environment: {kind: table, height: 0.723, distance: 0.324}
method: ellipsoid
