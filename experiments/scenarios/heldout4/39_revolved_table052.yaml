# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 39_revolved_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/39_revolved.obj, mass: 0.294, xy: [0.415, -0.08], yaw: 2.237, max_regions: 3}
environment: {kind: table, height: 0.519, distance: 0.32}
method: ellipsoid
