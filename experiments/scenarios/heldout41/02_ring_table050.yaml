# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 02_ring_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/02_ring.stl, mass: 0.03, xy: [0.504, 0.083], yaw: 3.59, max_regions: 1}
environment: {kind: table, height: 0.504, distance: 0.339}
method: ellipsoid
