# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 06_ring_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/06_ring.stl, mass: 0.149, xy: [0.407, -0.242], yaw: 5.031, max_regions: 1}
environment: {kind: table, height: 0.425, distance: 0.293}
method: ellipsoid
