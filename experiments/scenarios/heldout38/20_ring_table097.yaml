# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 20_ring_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/20_ring.obj, mass: 0.048, xy: [0.484, -0.145], yaw: 0.365, max_regions: 1}
environment: {kind: table, height: 0.97, distance: 0.315}
method: ellipsoid
