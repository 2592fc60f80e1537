# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 23_ring_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/23_ring.obj, mass: 0.127, xy: [0.5, -0.282], yaw: 4.814, max_regions: 1}
environment: {kind: table, height: 0.694, distance: 0.343}
method: ellipsoid
