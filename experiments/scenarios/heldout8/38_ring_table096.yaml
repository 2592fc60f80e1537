# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 38_ring_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/38_ring.stl, mass: 0.085, xy: [0.53, -0.033], yaw: 3.758, max_regions: 1}
environment: {kind: table, height: 0.956, distance: 0.376}
method: ellipsoid
