# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 31_prism7_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/31_prism7.stl, mass: 0.535, xy: [0.502, 0.06], yaw: 1.64, max_regions: 1}
environment: {kind: table, height: 1.086, distance: 0.297}
method: ellipsoid
