# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 20_ring_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/20_ring.stl, mass: 0.048, xy: [0.506, 0.001], yaw: 4.827, max_regions: 1}
environment: {kind: table, height: 0.966, distance: 0.378}
method: ellipsoid
