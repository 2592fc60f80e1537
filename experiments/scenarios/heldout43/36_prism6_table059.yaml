# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 36_prism6_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/36_prism6.stl, mass: 0.121, xy: [0.425, -0.184], yaw: 2.505, max_regions: 1}
environment: {kind: table, height: 0.589, distance: 0.283}
method: ellipsoid
