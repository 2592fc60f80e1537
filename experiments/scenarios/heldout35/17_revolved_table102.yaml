# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 17_revolved_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/17_revolved.obj, mass: 0.477, xy: [0.466, -0.124], yaw: 1.236, max_regions: 3}
environment: {kind: table, height: 1.02, distance: 0.306}
method: ellipsoid
