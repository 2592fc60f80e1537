# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 07_ring_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/07_ring.stl, mass: 0.047, xy: [0.532, 0.05], yaw: 4.256, max_regions: 1}
environment: {kind: table, height: 1.045, distance: 0.348}
method: ellipsoid
