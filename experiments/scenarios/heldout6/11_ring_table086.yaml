# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 11_ring_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/11_ring.stl, mass: 0.059, xy: [0.525, -0.002], yaw: 1.174, max_regions: 1}
environment: {kind: table, height: 0.858, distance: 0.374}
method: ellipsoid
