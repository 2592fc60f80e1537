# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 14_ring_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/14_ring.stl, mass: 0.076, xy: [0.41, -0.216], yaw: 4.17, max_regions: 1}
environment: {kind: table, height: 1.087, distance: 0.308}
method: ellipsoid
