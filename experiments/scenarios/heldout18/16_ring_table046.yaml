# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 16_ring_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/16_ring.obj, mass: 0.054, xy: [0.517, -0.12], yaw: 5.999, max_regions: 1}
environment: {kind: table, height: 0.462, distance: 0.313}
method: ellipsoid
