# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 03_prism8_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/03_prism8.obj, mass: 0.234, xy: [0.412, -0.195], yaw: 5.288, max_regions: 1}
environment: {kind: table, height: 0.753, distance: 0.332}
method: ellipsoid
