# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 22_ring_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/22_ring.stl, mass: 0.03, xy: [0.48, -0.174], yaw: 5.955, max_regions: 1}
environment: {kind: table, height: 0.847, distance: 0.368}
method: ellipsoid
