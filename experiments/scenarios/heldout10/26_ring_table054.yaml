# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 26_ring_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/26_ring.obj, mass: 0.032, xy: [0.414, -0.252], yaw: 1.656, max_regions: 1}
environment: {kind: table, height: 0.537, distance: 0.315}
method: ellipsoid
