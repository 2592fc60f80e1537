# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 10_ring_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/10_ring.obj, mass: 0.064, xy: [0.504, -0.254], yaw: 3.068, max_regions: 1}
environment: {kind: table, height: 0.582, distance: 0.326}
method: ellipsoid
