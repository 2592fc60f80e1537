# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 05_ring_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/05_ring.obj, mass: 0.03, xy: [0.467, 0.004], yaw: 2.364, max_regions: 1}
environment: {kind: table, height: 0.726, distance: 0.311}
method: ellipsoid
