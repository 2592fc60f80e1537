# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 36_ring_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/36_ring.stl, mass: 0.077, xy: [0.413, -0.063], yaw: 3.841, max_regions: 1}
environment: {kind: table, height: 0.704, distance: 0.285}
method: ellipsoid
