# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 29_ring_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/29_ring.obj, mass: 0.047, xy: [0.475, -0.214], yaw: 4.806, max_regions: 1}
environment: {kind: table, height: 0.533, distance: 0.324}
method: ellipsoid
