# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 10_ring_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/10_ring.obj, mass: 0.081, xy: [0.464, 0.08], yaw: 5.259, max_regions: 1}
environment: {kind: table, height: 1.054, distance: 0.322}
method: ellipsoid
