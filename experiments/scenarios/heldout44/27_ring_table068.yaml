# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 27_ring_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/27_ring.obj, mass: 0.093, xy: [0.546, 0.076], yaw: 4.894, max_regions: 1}
environment: {kind: table, height: 0.675, distance: 0.333}
method: ellipsoid
