# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 28_revolved_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/28_revolved.obj, mass: 0.224, xy: [0.418, 0.116], yaw: 4.595, max_regions: 3}
environment: {kind: table, height: 0.609, distance: 0.291}
method: ellipsoid
