# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 14_revolved_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/14_revolved.stl, mass: 0.259, xy: [0.501, -0.211], yaw: 5.351, max_regions: 3}
environment: {kind: table, height: 0.91, distance: 0.344}
method: ellipsoid
