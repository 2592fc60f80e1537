# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 34_revolved_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/34_revolved.stl, mass: 0.835, xy: [0.473, -0.169], yaw: 0.351, max_regions: 3}
environment: {kind: table, height: 0.462, distance: 0.36}
method: ellipsoid
