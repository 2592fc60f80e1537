# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 25_ring_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/25_ring.obj, mass: 0.1, xy: [0.484, 0.043], yaw: 0.846, max_regions: 1}
environment: {kind: table, height: 0.696, distance: 0.363}
method: ellipsoid
