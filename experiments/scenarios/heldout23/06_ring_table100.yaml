# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 06_ring_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/06_ring.stl, mass: 0.043, xy: [0.498, 0.005], yaw: 3.957, max_regions: 1}
environment: {kind: table, height: 1.001, distance: 0.34}
method: ellipsoid
