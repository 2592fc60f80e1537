# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 08_ring_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/08_ring.obj, mass: 0.045, xy: [0.532, -0.048], yaw: 5.074, max_regions: 1}
environment: {kind: table, height: 1.014, distance: 0.309}
method: ellipsoid
