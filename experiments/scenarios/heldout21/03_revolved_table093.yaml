# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 03_revolved_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/03_revolved.stl, mass: 0.433, xy: [0.525, -0.053], yaw: 4.586, max_regions: 3}
environment: {kind: table, height: 0.932, distance: 0.29}
method: ellipsoid
