# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 13_revolved_table065
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/13_revolved.obj, mass: 0.185, xy: [0.547, 0.095], yaw: 5.818, max_regions: 3}
environment: {kind: table, height: 0.65, distance: 0.306}
method: ellipsoid
