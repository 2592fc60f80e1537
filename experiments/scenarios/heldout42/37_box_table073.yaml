# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 37_box_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/37_box.obj, mass: 0.405, xy: [0.497, -0.117], yaw: 0.738, max_regions: 1}
environment: {kind: table, height: 0.734, distance: 0.35}
method: ellipsoid
