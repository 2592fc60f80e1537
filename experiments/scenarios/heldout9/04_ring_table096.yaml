# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 04_ring_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/04_ring.obj, mass: 0.135, xy: [0.512, -0.24], yaw: 3.903, max_regions: 1}
environment: {kind: table, height: 0.959, distance: 0.36}
method: ellipsoid
