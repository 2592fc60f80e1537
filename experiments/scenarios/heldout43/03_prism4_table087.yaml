# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 03_prism4_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/03_prism4.stl, mass: 0.203, xy: [0.539, 0.103], yaw: 0.713, max_regions: 1}
environment: {kind: table, height: 0.867, distance: 0.372}
method: ellipsoid
