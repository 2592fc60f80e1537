# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 32_ring_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/32_ring.stl, mass: 0.068, xy: [0.509, -0.208], yaw: 3.4, max_regions: 1}
environment: {kind: table, height: 0.765, distance: 0.364}
method: ellipsoid
