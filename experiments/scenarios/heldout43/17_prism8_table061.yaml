# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 17_prism8_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/17_prism8.obj, mass: 0.44, xy: [0.49, 0.098], yaw: 1.64, max_regions: 1}
environment: {kind: table, height: 0.609, distance: 0.324}
method: ellipsoid
