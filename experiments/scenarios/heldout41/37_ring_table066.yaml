# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 37_ring_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/37_ring.stl, mass: 0.038, xy: [0.515, -0.255], yaw: 1.713, max_regions: 1}
environment: {kind: table, height: 0.658, distance: 0.347}
method: ellipsoid
