# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 33_revolved_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/33_revolved.obj, mass: 0.298, xy: [0.51, 0.038], yaw: 2.997, max_regions: 3}
environment: {kind: table, height: 0.674, distance: 0.334}
method: ellipsoid
