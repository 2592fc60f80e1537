# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 37_ring_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/37_ring.obj, mass: 0.145, xy: [0.536, 0.093], yaw: 4.515, max_regions: 1}
environment: {kind: table, height: 0.85, distance: 0.314}
method: ellipsoid
