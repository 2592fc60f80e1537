# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 06_prism5_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/06_prism5.obj, mass: 0.166, xy: [0.513, -0.036], yaw: 4.495, max_regions: 1}
environment: {kind: table, height: 0.411, distance: 0.297}
method: ellipsoid
