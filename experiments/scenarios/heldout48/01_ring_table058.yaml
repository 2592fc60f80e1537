# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 01_ring_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/01_ring.obj, mass: 0.048, xy: [0.533, 0.141], yaw: 0.352, max_regions: 1}
environment: {kind: table, height: 0.578, distance: 0.311}
method: ellipsoid
