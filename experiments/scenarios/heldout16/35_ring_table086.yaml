# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 35_ring_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/35_ring.stl, mass: 0.03, xy: [0.55, -0.169], yaw: 5.403, max_regions: 1}
environment: {kind: table, height: 0.861, distance: 0.325}
method: ellipsoid
