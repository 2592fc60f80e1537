# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 21_ring_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/21_ring.obj, mass: 0.082, xy: [0.443, -0.179], yaw: 4.11, max_regions: 1}
environment: {kind: table, height: 0.662, distance: 0.347}
method: ellipsoid
