# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 03_revolved_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/03_revolved.stl, mass: 0.336, xy: [0.437, 0.041], yaw: 4.188, max_regions: 3}
environment: {kind: table, height: 0.926, distance: 0.346}
method: ellipsoid
