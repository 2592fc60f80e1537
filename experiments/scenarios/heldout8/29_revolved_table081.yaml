# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 29_revolved_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/29_revolved.stl, mass: 0.449, xy: [0.444, -0.108], yaw: 0.516, max_regions: 3}
environment: {kind: table, height: 0.814, distance: 0.322}
method: ellipsoid
