# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 35_ring_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/35_ring.obj, mass: 0.061, xy: [0.478, 0.137], yaw: 3.932, max_regions: 1}
environment: {kind: table, height: 0.986, distance: 0.37}
method: ellipsoid
