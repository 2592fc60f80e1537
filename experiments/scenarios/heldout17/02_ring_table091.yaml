# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 02_ring_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/02_ring.obj, mass: 0.049, xy: [0.527, -0.032], yaw: 0.484, max_regions: 1}
environment: {kind: table, height: 0.914, distance: 0.289}
method: ellipsoid
