# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 18_prism8_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/18_prism8.stl, mass: 0.159, xy: [0.521, -0.059], yaw: 0.597, max_regions: 1}
environment: {kind: table, height: 0.708, distance: 0.32}
method: ellipsoid
