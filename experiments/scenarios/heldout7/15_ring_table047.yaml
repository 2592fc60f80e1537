# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 15_ring_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/15_ring.stl, mass: 0.077, xy: [0.401, -0.203], yaw: 0.271, max_regions: 1}
environment: {kind: table, height: 0.473, distance: 0.298}
method: ellipsoid
