# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 10_ring_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/10_ring.stl, mass: 0.038, xy: [0.458, -0.012], yaw: 5.901, max_regions: 1}
environment: {kind: table, height: 0.602, distance: 0.3}
method: ellipsoid
