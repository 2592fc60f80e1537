# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 38_ring_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/38_ring.stl, mass: 0.037, xy: [0.454, 0.084], yaw: 3.523, max_regions: 1}
environment: {kind: table, height: 0.622, distance: 0.364}
method: ellipsoid
