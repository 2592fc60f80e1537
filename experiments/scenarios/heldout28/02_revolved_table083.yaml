# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 02_revolved_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/02_revolved.obj, mass: 0.324, xy: [0.538, -0.104], yaw: 0.223, max_regions: 3}
environment: {kind: table, height: 0.833, distance: 0.354}
method: ellipsoid
