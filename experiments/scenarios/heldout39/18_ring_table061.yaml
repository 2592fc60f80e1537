# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 18_ring_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/18_ring.stl, mass: 0.076, xy: [0.521, 0.035], yaw: 2.654, max_regions: 1}
environment: {kind: table, height: 0.612, distance: 0.305}
method: ellipsoid
