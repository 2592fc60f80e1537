# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 37_ring_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/37_ring.stl, mass: 0.057, xy: [0.41, 0.103], yaw: 0.948, max_regions: 1}
environment: {kind: table, height: 0.734, distance: 0.296}
method: ellipsoid
