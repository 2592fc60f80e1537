# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 09_ring_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/09_ring.stl, mass: 0.093, xy: [0.485, -0.213], yaw: 0.238, max_regions: 1}
environment: {kind: table, height: 1.04, distance: 0.335}
method: ellipsoid
