# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 32_revolved_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/32_revolved.stl, mass: 0.983, xy: [0.457, -0.018], yaw: 4.153, max_regions: 3}
environment: {kind: table, height: 0.715, distance: 0.345}
method: ellipsoid
