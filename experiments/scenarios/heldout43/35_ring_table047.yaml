# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 35_ring_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/35_ring.stl, mass: 0.088, xy: [0.464, -0.104], yaw: 3.905, max_regions: 1}
environment: {kind: table, height: 0.466, distance: 0.364}
method: ellipsoid
