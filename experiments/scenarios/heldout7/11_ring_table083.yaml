# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 11_ring_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/11_ring.stl, mass: 0.083, xy: [0.416, 0.096], yaw: 2.287, max_regions: 1}
environment: {kind: table, height: 0.828, distance: 0.3}
method: ellipsoid
