# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 10_roll_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/10_roll.obj, mass: 0.173, xy: [0.467, -0.056], yaw: 3.276, max_regions: 1}
environment: {kind: table, height: 0.882, distance: 0.349}
method: ellipsoid
