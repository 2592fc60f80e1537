# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 36_revolved_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/36_revolved.stl, mass: 0.203, xy: [0.522, 0.131], yaw: 0.161, max_regions: 3}
environment: {kind: table, height: 0.613, distance: 0.287}
method: ellipsoid
