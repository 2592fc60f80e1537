# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 07_revolved_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/07_revolved.stl, mass: 0.205, xy: [0.437, -0.155], yaw: 0.67, max_regions: 3}
environment: {kind: table, height: 1.017, distance: 0.342}
method: ellipsoid
