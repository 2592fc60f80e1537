# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 00_ring_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/00_ring.obj, mass: 0.03, xy: [0.467, -0.012], yaw: 1.7, max_regions: 1}
environment: {kind: table, height: 1.09, distance: 0.349}
method: ellipsoid
