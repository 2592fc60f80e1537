# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 38_ring_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/38_ring.obj, mass: 0.03, xy: [0.512, 0.141], yaw: 5.847, max_regions: 1}
environment: {kind: table, height: 0.483, distance: 0.36}
method: ellipsoid
