# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 07_ring_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/07_ring.obj, mass: 0.156, xy: [0.447, 0.146], yaw: 4.613, max_regions: 1}
environment: {kind: table, height: 0.779, distance: 0.335}
method: ellipsoid
