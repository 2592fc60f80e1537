# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 23_revolved_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/23_revolved.stl, mass: 0.625, xy: [0.474, -0.103], yaw: 5.619, max_regions: 3}
environment: {kind: table, height: 0.428, distance: 0.34}
method: ellipsoid
