# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 08_can_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/08_can.obj, mass: 0.414, xy: [0.488, -0.099], yaw: 0.794, max_regions: 1}
environment: {kind: table, height: 0.521, distance: 0.353}
method: ellipsoid
