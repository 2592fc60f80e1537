# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 18_revolved_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/18_revolved.stl, mass: 0.144, xy: [0.544, -0.256], yaw: 3.754, max_regions: 3}
environment: {kind: table, height: 1.056, distance: 0.339}
method: ellipsoid
