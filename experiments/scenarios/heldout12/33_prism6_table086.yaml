# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 33_prism6_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/33_prism6.stl, mass: 1.001, xy: [0.515, 0.007], yaw: 4.545, max_regions: 1}
environment: {kind: table, height: 0.862, distance: 0.334}
method: ellipsoid
