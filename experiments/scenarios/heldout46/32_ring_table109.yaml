# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 32_ring_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/32_ring.obj, mass: 0.03, xy: [0.424, -0.297], yaw: 3.194, max_regions: 1}
environment: {kind: table, height: 1.087, distance: 0.302}
method: ellipsoid
