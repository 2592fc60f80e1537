# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 36_ring_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/36_ring.stl, mass: 0.061, xy: [0.546, -0.086], yaw: 2.286, max_regions: 1}
environment: {kind: table, height: 0.492, distance: 0.292}
method: ellipsoid
