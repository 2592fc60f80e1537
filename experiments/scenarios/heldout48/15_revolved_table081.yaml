# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 15_revolved_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/15_revolved.obj, mass: 0.121, xy: [0.482, 0.084], yaw: 3.559, max_regions: 3}
environment: {kind: table, height: 0.807, distance: 0.371}
method: ellipsoid
