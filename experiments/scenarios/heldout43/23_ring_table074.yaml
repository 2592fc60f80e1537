# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 23_ring_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/23_ring.obj, mass: 0.103, xy: [0.471, -0.039], yaw: 3.523, max_regions: 1}
environment: {kind: table, height: 0.741, distance: 0.301}
method: ellipsoid
