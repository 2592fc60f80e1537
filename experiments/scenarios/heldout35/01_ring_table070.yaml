# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 01_ring_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/01_ring.stl, mass: 0.037, xy: [0.524, 0.087], yaw: 5.641, max_regions: 1}
environment: {kind: table, height: 0.695, distance: 0.281}
method: ellipsoid
