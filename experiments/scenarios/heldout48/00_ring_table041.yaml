# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 00_ring_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/00_ring.stl, mass: 0.111, xy: [0.542, 0.103], yaw: 2.977, max_regions: 1}
environment: {kind: table, height: 0.411, distance: 0.304}
method: ellipsoid
