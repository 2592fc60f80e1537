# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 36_ring_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/36_ring.obj, mass: 0.03, xy: [0.434, -0.024], yaw: 0.981, max_regions: 1}
environment: {kind: table, height: 0.88, distance: 0.31}
method: ellipsoid
