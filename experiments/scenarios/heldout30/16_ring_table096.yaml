# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 16_ring_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/16_ring.obj, mass: 0.035, xy: [0.529, -0.156], yaw: 4.732, max_regions: 1}
environment: {kind: table, height: 0.957, distance: 0.314}
method: ellipsoid
