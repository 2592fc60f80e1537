# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 35_ring_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/35_ring.stl, mass: 0.121, xy: [0.47, 0.036], yaw: 4.907, max_regions: 1}
environment: {kind: table, height: 1, distance: 0.317}
method: ellipsoid
