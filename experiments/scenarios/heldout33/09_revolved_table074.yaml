# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 09_revolved_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/09_revolved.obj, mass: 0.19, xy: [0.434, 0.116], yaw: 6.228, max_regions: 3}
environment: {kind: table, height: 0.739, distance: 0.327}
method: ellipsoid
