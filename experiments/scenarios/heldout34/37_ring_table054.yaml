# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 37_ring_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/37_ring.stl, mass: 0.072, xy: [0.486, -0.007], yaw: 4.731, max_regions: 1}
environment: {kind: table, height: 0.535, distance: 0.352}
method: ellipsoid
