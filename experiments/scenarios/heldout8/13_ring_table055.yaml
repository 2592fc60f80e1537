# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 13_ring_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/13_ring.stl, mass: 0.125, xy: [0.516, 0.145], yaw: 1.62, max_regions: 1}
environment: {kind: table, height: 0.549, distance: 0.338}
method: ellipsoid
