# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 27_revolved_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/27_revolved.obj, mass: 0.543, xy: [0.416, 0.146], yaw: 0.182, max_regions: 3}
environment: {kind: table, height: 0.835, distance: 0.306}
method: ellipsoid
