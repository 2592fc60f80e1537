# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 21_revolved_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/21_revolved.stl, mass: 0.218, xy: [0.522, -0.078], yaw: 1.593, max_regions: 3}
environment: {kind: table, height: 0.458, distance: 0.35}
method: ellipsoid
