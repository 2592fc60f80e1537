# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 08_revolved_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/08_revolved.stl, mass: 0.758, xy: [0.504, -0.283], yaw: 0.566, max_regions: 3}
environment: {kind: table, height: 0.984, distance: 0.318}
method: ellipsoid
