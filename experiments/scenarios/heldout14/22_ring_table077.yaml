# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 22_ring_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/22_ring.stl, mass: 0.067, xy: [0.493, -0.188], yaw: 1.5, max_regions: 1}
environment: {kind: table, height: 0.767, distance: 0.362}
method: ellipsoid
