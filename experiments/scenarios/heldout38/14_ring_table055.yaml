# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 14_ring_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/14_ring.stl, mass: 0.057, xy: [0.514, -0.247], yaw: 0.537, max_regions: 1}
environment: {kind: table, height: 0.546, distance: 0.362}
method: ellipsoid
