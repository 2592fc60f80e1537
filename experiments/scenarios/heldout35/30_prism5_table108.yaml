# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 30_prism5_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/30_prism5.stl, mass: 0.158, xy: [0.445, -0.076], yaw: 5.211, max_regions: 1}
environment: {kind: table, height: 1.082, distance: 0.286}
method: ellipsoid
