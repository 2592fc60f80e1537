# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 11_ring_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/11_ring.stl, mass: 0.032, xy: [0.515, -0.036], yaw: 4.928, max_regions: 1}
environment: {kind: table, height: 0.695, distance: 0.299}
method: ellipsoid
