# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 09_ring_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/09_ring.stl, mass: 0.039, xy: [0.483, 0.126], yaw: 3.295, max_regions: 1}
environment: {kind: table, height: 0.445, distance: 0.332}
method: ellipsoid
