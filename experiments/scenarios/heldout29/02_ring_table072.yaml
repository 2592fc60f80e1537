# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 02_ring_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/02_ring.obj, mass: 0.036, xy: [0.49, 0.013], yaw: 1.8, max_regions: 1}
environment: {kind: table, height: 0.717, distance: 0.364}
method: ellipsoid
