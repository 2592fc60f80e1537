# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 04_ring_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/04_ring.stl, mass: 0.052, xy: [0.435, 0.084], yaw: 1.89, max_regions: 1}
environment: {kind: table, height: 1.07, distance: 0.329}
method: ellipsoid
