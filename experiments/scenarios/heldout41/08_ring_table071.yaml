# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 08_ring_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/08_ring.obj, mass: 0.134, xy: [0.508, -0.2], yaw: 5.469, max_regions: 1}
environment: {kind: table, height: 0.706, distance: 0.339}
method: ellipsoid
