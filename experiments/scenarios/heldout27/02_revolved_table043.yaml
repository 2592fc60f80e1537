# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 02_revolved_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/02_revolved.stl, mass: 0.624, xy: [0.462, -0.168], yaw: 4.365, max_regions: 3}
environment: {kind: table, height: 0.427, distance: 0.297}
method: ellipsoid
