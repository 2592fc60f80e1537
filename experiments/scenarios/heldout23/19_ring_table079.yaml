# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 19_ring_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/19_ring.stl, mass: 0.065, xy: [0.48, 0.005], yaw: 0.012, max_regions: 1}
environment: {kind: table, height: 0.788, distance: 0.297}
method: ellipsoid
