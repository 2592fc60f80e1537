# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 17_revolved_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/17_revolved.stl, mass: 0.306, xy: [0.515, -0.051], yaw: 5.016, max_regions: 3}
environment: {kind: table, height: 0.767, distance: 0.344}
method: ellipsoid
