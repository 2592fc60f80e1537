# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 19_ring_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/19_ring.stl, mass: 0.062, xy: [0.474, 0.118], yaw: 1.389, max_regions: 1}
environment: {kind: table, height: 0.491, distance: 0.376}
method: ellipsoid
