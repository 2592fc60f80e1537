# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 20_revolved_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/20_revolved.obj, mass: 0.398, xy: [0.528, -0.029], yaw: 4.095, max_regions: 3}
environment: {kind: table, height: 0.9, distance: 0.342}
method: ellipsoid
