# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 28_ring_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/28_ring.obj, mass: 0.057, xy: [0.509, -0.067], yaw: 2.639, max_regions: 1}
environment: {kind: table, height: 0.512, distance: 0.38}
method: ellipsoid
