# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 25_ring_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/25_ring.stl, mass: 0.03, xy: [0.54, 0.025], yaw: 1.264, max_regions: 1}
environment: {kind: table, height: 0.706, distance: 0.359}
method: ellipsoid
