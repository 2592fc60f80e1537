# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 14_ring_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/14_ring.stl, mass: 0.046, xy: [0.484, 0.123], yaw: 0.673, max_regions: 1}
environment: {kind: table, height: 1.08, distance: 0.335}
method: ellipsoid
