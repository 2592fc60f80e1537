# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 13_ring_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/13_ring.stl, mass: 0.066, xy: [0.522, 0.027], yaw: 5.105, max_regions: 1}
environment: {kind: table, height: 0.751, distance: 0.335}
method: ellipsoid
