# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 04_ring_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/04_ring.stl, mass: 0.059, xy: [0.416, -0.292], yaw: 1.775, max_regions: 1}
environment: {kind: table, height: 0.994, distance: 0.309}
method: ellipsoid
