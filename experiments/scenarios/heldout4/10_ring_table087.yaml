# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 10_ring_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/10_ring.stl, mass: 0.075, xy: [0.489, -0.235], yaw: 4.08, max_regions: 1}
environment: {kind: table, height: 0.868, distance: 0.292}
method: ellipsoid
