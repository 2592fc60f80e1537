# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 37_ring_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/37_ring.obj, mass: 0.038, xy: [0.457, 0.062], yaw: 3.549, max_regions: 1}
environment: {kind: table, height: 1.066, distance: 0.353}
method: ellipsoid
