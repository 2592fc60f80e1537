# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 14_revolved_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/14_revolved.stl, mass: 0.539, xy: [0.49, -0.263], yaw: 5.545, max_regions: 3}
environment: {kind: table, height: 0.682, distance: 0.351}
method: ellipsoid
