# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 09_ring_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/09_ring.obj, mass: 0.094, xy: [0.543, -0.207], yaw: 2.914, max_regions: 1}
environment: {kind: table, height: 0.754, distance: 0.375}
method: ellipsoid
