# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 16_ring_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/16_ring.stl, mass: 0.1, xy: [0.502, 0.09], yaw: 1.41, max_regions: 1}
environment: {kind: table, height: 0.951, distance: 0.289}
method: ellipsoid
