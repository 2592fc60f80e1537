# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 28_prism5_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/28_prism5.stl, mass: 0.397, xy: [0.456, -0.26], yaw: 4.644, max_regions: 1}
environment: {kind: table, height: 0.522, distance: 0.325}
method: ellipsoid
