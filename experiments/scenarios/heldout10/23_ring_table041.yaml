# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 23_ring_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/23_ring.obj, mass: 0.053, xy: [0.515, -0.079], yaw: 5.417, max_regions: 1}
environment: {kind: table, height: 0.408, distance: 0.295}
method: ellipsoid
