# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 38_revolved_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/38_revolved.stl, mass: 0.945, xy: [0.543, -0.299], yaw: 0.534, max_regions: 3}
environment: {kind: table, height: 1.028, distance: 0.342}
method: ellipsoid
