# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 12_ring_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/12_ring.obj, mass: 0.037, xy: [0.538, 0.022], yaw: 1.622, max_regions: 1}
environment: {kind: table, height: 0.481, distance: 0.361}
method: ellipsoid
