# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 10_ring_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/10_ring.obj, mass: 0.034, xy: [0.509, 0.1], yaw: 0.963, max_regions: 1}
environment: {kind: table, height: 0.902, distance: 0.359}
method: ellipsoid
