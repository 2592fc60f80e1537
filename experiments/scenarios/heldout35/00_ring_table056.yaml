# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 00_ring_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/00_ring.stl, mass: 0.056, xy: [0.5, 0.044], yaw: 4.142, max_regions: 1}
environment: {kind: table, height: 0.56, distance: 0.374}
method: ellipsoid
