# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 08_ring_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/08_ring.stl, mass: 0.03, xy: [0.413, -0.154], yaw: 4.837, max_regions: 1}
environment: {kind: table, height: 0.968, distance: 0.325}
method: ellipsoid
