# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 05_ring_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/05_ring.obj, mass: 0.113, xy: [0.474, -0.031], yaw: 0.574, max_regions: 1}
environment: {kind: table, height: 1.038, distance: 0.347}
method: ellipsoid
