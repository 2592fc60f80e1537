# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 35_ring_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/35_ring.obj, mass: 0.064, xy: [0.498, -0.154], yaw: 4.006, max_regions: 1}
environment: {kind: table, height: 0.481, distance: 0.327}
method: ellipsoid
