# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 39_ring_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/39_ring.obj, mass: 0.043, xy: [0.485, -0.121], yaw: 3.017, max_regions: 1}
environment: {kind: table, height: 0.802, distance: 0.312}
method: ellipsoid
