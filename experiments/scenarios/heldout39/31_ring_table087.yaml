# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 31_ring_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/31_ring.stl, mass: 0.041, xy: [0.454, 0.104], yaw: 3.118, max_regions: 1}
environment: {kind: table, height: 0.868, distance: 0.308}
method: ellipsoid
