# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 15_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/15_roll.obj, mass: 0.365, xy: [0.542, -0.044], yaw: 4.606, max_regions: 1}
environment: {kind: table, height: 0.583, distance: 0.359}
method: ellipsoid
