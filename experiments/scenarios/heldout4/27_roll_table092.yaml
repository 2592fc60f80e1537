# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 27_roll_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/27_roll.obj, mass: 0.03, xy: [0.51, -0.209], yaw: 6.255, max_regions: 1}
environment: {kind: table, height: 0.924, distance: 0.369}
method: ellipsoid
