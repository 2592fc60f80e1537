# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 00_ring_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/00_ring.stl, mass: 0.161, xy: [0.47, -0.164], yaw: 1.749, max_regions: 1}
environment: {kind: table, height: 0.975, distance: 0.36}
method: ellipsoid
