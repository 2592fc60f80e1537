# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 13_revolved_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/13_revolved.stl, mass: 0.305, xy: [0.465, 0.143], yaw: 4.135, max_regions: 3}
environment: {kind: table, height: 0.741, distance: 0.283}
method: ellipsoid
