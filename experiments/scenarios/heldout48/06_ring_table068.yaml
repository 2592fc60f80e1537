# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 06_ring_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/06_ring.obj, mass: 0.126, xy: [0.535, -0.127], yaw: 0.143, max_regions: 1}
environment: {kind: table, height: 0.675, distance: 0.355}
method: ellipsoid
