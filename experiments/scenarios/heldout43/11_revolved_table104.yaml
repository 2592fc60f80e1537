# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 11_revolved_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/11_revolved.obj, mass: 0.575, xy: [0.43, -0.122], yaw: 4.157, max_regions: 3}
environment: {kind: table, height: 1.04, distance: 0.289}
method: ellipsoid
