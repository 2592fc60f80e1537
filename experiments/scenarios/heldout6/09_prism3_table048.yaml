# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 09_prism3_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/09_prism3.stl, mass: 0.164, xy: [0.502, 0.089], yaw: 2.372, max_regions: 1}
environment: {kind: table, height: 0.485, distance: 0.296}
method: ellipsoid
