# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 02_ring_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/02_ring.obj, mass: 0.041, xy: [0.478, -0.254], yaw: 4.703, max_regions: 1}
environment: {kind: table, height: 0.595, distance: 0.339}
method: ellipsoid
