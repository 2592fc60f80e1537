# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 19_ring_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/19_ring.stl, mass: 0.15, xy: [0.519, -0.271], yaw: 3.447, max_regions: 1}
environment: {kind: table, height: 0.863, distance: 0.377}
method: ellipsoid
