# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 34_can_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/34_can.stl, mass: 0.163, xy: [0.452, -0.26], yaw: 4.201, max_regions: 1}
environment: {kind: table, height: 0.411, distance: 0.311}
method: ellipsoid
