# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 24_can_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/24_can.stl, mass: 0.282, xy: [0.469, 0.04], yaw: 3.157, max_regions: 1}
environment: {kind: table, height: 1.081, distance: 0.299}
method: ellipsoid
