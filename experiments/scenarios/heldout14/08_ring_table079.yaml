# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 08_ring_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/08_ring.stl, mass: 0.069, xy: [0.461, -0.129], yaw: 0.87, max_regions: 1}
environment: {kind: table, height: 0.794, distance: 0.342}
method: ellipsoid
