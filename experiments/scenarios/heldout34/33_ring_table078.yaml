# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 33_ring_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/33_ring.obj, mass: 0.086, xy: [0.457, -0.256], yaw: 6.188, max_regions: 1}
environment: {kind: table, height: 0.777, distance: 0.302}
method: ellipsoid
