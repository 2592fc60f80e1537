# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 15_prism6_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/15_prism6.stl, mass: 0.255, xy: [0.489, -0.285], yaw: 6.276, max_regions: 1}
environment: {kind: table, height: 0.754, distance: 0.378}
method: ellipsoid
