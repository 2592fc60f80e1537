# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 20_prism7_table040
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/20_prism7.stl, mass: 0.5, xy: [0.421, 0.111], yaw: 2.106, max_regions: 1}
environment: {kind: table, height: 0.404, distance: 0.31}
method: ellipsoid
