# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 09_ring_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/09_ring.obj, mass: 0.033, xy: [0.531, 0.011], yaw: 2.338, max_regions: 1}
environment: {kind: table, height: 0.866, distance: 0.293}
method: ellipsoid
