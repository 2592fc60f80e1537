# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 12_can_table050
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/12_can.obj, mass: 0.374, xy: [0.53, -0.29], yaw: 2.737, max_regions: 1}
environment: {kind: table, height: 0.5, distance: 0.295}
method: ellipsoid
