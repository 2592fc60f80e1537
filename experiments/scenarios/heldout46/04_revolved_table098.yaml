# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 04_revolved_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/04_revolved.stl, mass: 0.513, xy: [0.506, -0.058], yaw: 0.677, max_regions: 3}
environment: {kind: table, height: 0.98, distance: 0.288}
method: ellipsoid
