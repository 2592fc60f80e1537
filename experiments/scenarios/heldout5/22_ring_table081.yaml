# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 22_ring_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/22_ring.stl, mass: 0.031, xy: [0.5, -0.258], yaw: 1.841, max_regions: 1}
environment: {kind: table, height: 0.814, distance: 0.364}
method: ellipsoid
