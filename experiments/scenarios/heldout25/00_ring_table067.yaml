# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 00_ring_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/00_ring.stl, mass: 0.03, xy: [0.436, 0.055], yaw: 3.88, max_regions: 1}
environment: {kind: table, height: 0.666, distance: 0.282}
method: ellipsoid
