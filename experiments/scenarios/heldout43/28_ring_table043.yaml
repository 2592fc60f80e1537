# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 28_ring_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/28_ring.obj, mass: 0.045, xy: [0.433, -0.045], yaw: 4.897, max_regions: 1}
environment: {kind: table, height: 0.433, distance: 0.294}
method: ellipsoid
