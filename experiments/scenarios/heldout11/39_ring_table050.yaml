# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 39_ring_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/39_ring.stl, mass: 0.178, xy: [0.456, -0.014], yaw: 2.699, max_regions: 1}
environment: {kind: table, height: 0.499, distance: 0.328}
method: ellipsoid
