# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 07_ring_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/07_ring.obj, mass: 0.066, xy: [0.487, -0.245], yaw: 1.28, max_regions: 1}
environment: {kind: table, height: 0.8, distance: 0.319}
method: ellipsoid
