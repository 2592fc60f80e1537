# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 38_ring_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/38_ring.stl, mass: 0.091, xy: [0.403, -0.209], yaw: 4.216, max_regions: 1}
environment: {kind: table, height: 0.534, distance: 0.293}
method: ellipsoid
