# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 25_ring_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/25_ring.obj, mass: 0.124, xy: [0.413, -0.03], yaw: 5.068, max_regions: 1}
environment: {kind: table, height: 0.917, distance: 0.282}
method: ellipsoid
