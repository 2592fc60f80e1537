# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 24_prism6_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/24_prism6.stl, mass: 0.07, xy: [0.531, 0.009], yaw: 2.005, max_regions: 1}
environment: {kind: table, height: 1.025, distance: 0.283}
method: ellipsoid
