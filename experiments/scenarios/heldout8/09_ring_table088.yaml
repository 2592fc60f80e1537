# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 09_ring_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/09_ring.obj, mass: 0.081, xy: [0.426, -0.288], yaw: 2.062, max_regions: 1}
environment: {kind: table, height: 0.885, distance: 0.334}
method: ellipsoid
