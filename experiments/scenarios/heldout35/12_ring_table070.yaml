# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 12_ring_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/12_ring.obj, mass: 0.082, xy: [0.491, -0.03], yaw: 2.297, max_regions: 1}
environment: {kind: table, height: 0.705, distance: 0.352}
method: ellipsoid
