# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 22_ring_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/22_ring.stl, mass: 0.05, xy: [0.513, -0.073], yaw: 1.929, max_regions: 1}
environment: {kind: table, height: 0.747, distance: 0.325}
method: ellipsoid
