# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 11_ring_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/11_ring.stl, mass: 0.03, xy: [0.498, 0.12], yaw: 0.178, max_regions: 1}
environment: {kind: table, height: 1.013, distance: 0.299}
method: ellipsoid
