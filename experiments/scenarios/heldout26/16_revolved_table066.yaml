# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 16_revolved_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/16_revolved.obj, mass: 0.488, xy: [0.474, 0.1], yaw: 5.704, max_regions: 3}
environment: {kind: table, height: 0.661, distance: 0.29}
method: ellipsoid
