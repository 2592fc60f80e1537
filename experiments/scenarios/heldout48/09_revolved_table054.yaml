# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 09_revolved_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/09_revolved.obj, mass: 0.425, xy: [0.541, -0.183], yaw: 6.072, max_regions: 3}
environment: {kind: table, height: 0.539, distance: 0.315}
method: ellipsoid
