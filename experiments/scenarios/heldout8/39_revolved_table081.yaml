# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 39_revolved_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/39_revolved.obj, mass: 0.175, xy: [0.437, -0.115], yaw: 3.27, max_regions: 3}
environment: {kind: table, height: 0.807, distance: 0.363}
method: ellipsoid
