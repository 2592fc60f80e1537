# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 02_ring_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/02_ring.stl, mass: 0.03, xy: [0.457, 0.013], yaw: 5.054, max_regions: 1}
environment: {kind: table, height: 1.081, distance: 0.284}
method: ellipsoid
