# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 18_revolved_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/18_revolved.stl, mass: 0.335, xy: [0.477, -0.269], yaw: 5.672, max_regions: 3}
environment: {kind: table, height: 0.425, distance: 0.298}
method: ellipsoid
