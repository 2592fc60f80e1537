# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 26_revolved_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/26_revolved.stl, mass: 0.285, xy: [0.487, -0.042], yaw: 3.051, max_regions: 3}
environment: {kind: table, height: 0.506, distance: 0.349}
method: ellipsoid
