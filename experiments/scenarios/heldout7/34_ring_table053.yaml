# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 34_ring_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/34_ring.obj, mass: 0.053, xy: [0.457, -0.207], yaw: 2.675, max_regions: 1}
environment: {kind: table, height: 0.532, distance: 0.281}
method: ellipsoid
