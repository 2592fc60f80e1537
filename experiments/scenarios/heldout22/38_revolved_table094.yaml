# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 38_revolved_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/38_revolved.stl, mass: 0.589, xy: [0.456, -0.011], yaw: 2.565, max_regions: 3}
environment: {kind: table, height: 0.938, distance: 0.326}
method: ellipsoid
