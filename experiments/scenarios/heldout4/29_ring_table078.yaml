# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 29_ring_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/29_ring.stl, mass: 0.032, xy: [0.492, -0.232], yaw: 2.031, max_regions: 1}
environment: {kind: table, height: 0.781, distance: 0.353}
method: ellipsoid
