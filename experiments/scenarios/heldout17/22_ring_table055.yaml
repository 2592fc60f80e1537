# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 22_ring_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/22_ring.stl, mass: 0.056, xy: [0.506, -0.215], yaw: 0.862, max_regions: 1}
environment: {kind: table, height: 0.553, distance: 0.292}
method: ellipsoid
