# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 15_ring_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/15_ring.stl, mass: 0.03, xy: [0.457, -0.29], yaw: 3.068, max_regions: 1}
environment: {kind: table, height: 0.668, distance: 0.318}
method: ellipsoid
