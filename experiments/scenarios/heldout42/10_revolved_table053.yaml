# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 10_revolved_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/10_revolved.stl, mass: 0.337, xy: [0.43, -0.272], yaw: 4.285, max_regions: 3}
environment: {kind: table, height: 0.532, distance: 0.316}
method: ellipsoid
