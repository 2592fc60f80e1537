# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 02_revolved_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/02_revolved.stl, mass: 0.515, xy: [0.453, 0.057], yaw: 1.707, max_regions: 3}
environment: {kind: table, height: 0.78, distance: 0.354}
method: ellipsoid
