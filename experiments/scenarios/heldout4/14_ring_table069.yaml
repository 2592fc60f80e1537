# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 14_ring_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/14_ring.stl, mass: 0.059, xy: [0.48, -0.287], yaw: 4.389, max_regions: 1}
environment: {kind: table, height: 0.689, distance: 0.379}
method: ellipsoid
