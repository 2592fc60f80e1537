# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 08_ring_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/08_ring.obj, mass: 0.039, xy: [0.43, 0.122], yaw: 3.614, max_regions: 1}
environment: {kind: table, height: 0.489, distance: 0.296}
method: ellipsoid
