# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 04_ring_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/04_ring.obj, mass: 0.148, xy: [0.482, -0.003], yaw: 0.851, max_regions: 1}
environment: {kind: table, height: 0.859, distance: 0.35}
method: ellipsoid
