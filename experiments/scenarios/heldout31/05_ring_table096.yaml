# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 05_ring_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/05_ring.obj, mass: 0.086, xy: [0.491, -0.244], yaw: 5.891, max_regions: 1}
environment: {kind: table, height: 0.962, distance: 0.298}
method: ellipsoid
