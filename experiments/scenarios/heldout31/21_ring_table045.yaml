# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 21_ring_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/21_ring.obj, mass: 0.151, xy: [0.499, -0.248], yaw: 1.921, max_regions: 1}
environment: {kind: table, height: 0.454, distance: 0.354}
method: ellipsoid
