# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 16_ring_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/16_ring.stl, mass: 0.044, xy: [0.51, -0.131], yaw: 2.008, max_regions: 1}
environment: {kind: table, height: 0.47, distance: 0.334}
method: ellipsoid
