# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 27_revolved_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/27_revolved.obj, mass: 0.458, xy: [0.514, -0.082], yaw: 5.382, max_regions: 3}
environment: {kind: table, height: 1.068, distance: 0.343}
method: ellipsoid
