# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 18_ring_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/18_ring.obj, mass: 0.096, xy: [0.451, -0.106], yaw: 0.365, max_regions: 1}
environment: {kind: table, height: 0.572, distance: 0.289}
method: ellipsoid
