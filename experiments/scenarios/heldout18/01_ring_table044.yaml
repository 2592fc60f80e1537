# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 01_ring_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/01_ring.stl, mass: 0.056, xy: [0.441, -0.123], yaw: 3.147, max_regions: 1}
environment: {kind: table, height: 0.444, distance: 0.3}
method: ellipsoid
