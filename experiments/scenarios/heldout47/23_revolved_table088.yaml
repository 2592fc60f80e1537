# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 23_revolved_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/23_revolved.stl, mass: 0.267, xy: [0.451, 0.13], yaw: 1.3, max_regions: 3}
environment: {kind: table, height: 0.885, distance: 0.301}
method: ellipsoid
