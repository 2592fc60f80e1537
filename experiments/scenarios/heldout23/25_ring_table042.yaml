# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 25_ring_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/25_ring.stl, mass: 0.031, xy: [0.504, -0.171], yaw: 2.925, max_regions: 1}
environment: {kind: table, height: 0.425, distance: 0.314}
method: ellipsoid
