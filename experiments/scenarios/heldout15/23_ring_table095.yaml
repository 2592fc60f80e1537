# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 23_ring_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/23_ring.stl, mass: 0.052, xy: [0.532, 0.078], yaw: 0.465, max_regions: 1}
environment: {kind: table, height: 0.95, distance: 0.375}
method: ellipsoid
