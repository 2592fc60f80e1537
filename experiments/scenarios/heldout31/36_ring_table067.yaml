# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 36_ring_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/36_ring.stl, mass: 0.078, xy: [0.451, -0.163], yaw: 1.914, max_regions: 1}
environment: {kind: table, height: 0.674, distance: 0.294}
method: ellipsoid
