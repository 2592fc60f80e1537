# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 14_ring_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/14_ring.stl, mass: 0.048, xy: [0.541, -0.101], yaw: 5.43, max_regions: 1}
environment: {kind: table, height: 0.725, distance: 0.34}
method: ellipsoid
