# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 39_ring_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/39_ring.stl, mass: 0.038, xy: [0.523, -0.248], yaw: 3.313, max_regions: 1}
environment: {kind: table, height: 0.949, distance: 0.285}
method: ellipsoid
