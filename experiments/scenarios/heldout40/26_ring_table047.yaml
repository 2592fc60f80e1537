# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 26_ring_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/26_ring.stl, mass: 0.038, xy: [0.468, -0.238], yaw: 3.124, max_regions: 1}
environment: {kind: table, height: 0.47, distance: 0.285}
method: ellipsoid
