# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 25_ring_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/25_ring.stl, mass: 0.046, xy: [0.536, -0.204], yaw: 1.416, max_regions: 1}
environment: {kind: table, height: 0.456, distance: 0.297}
method: ellipsoid
