# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 04_prism5_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/04_prism5.stl, mass: 0.112, xy: [0.449, -0.165], yaw: 0.501, max_regions: 1}
environment: {kind: table, height: 0.545, distance: 0.318}
method: ellipsoid
