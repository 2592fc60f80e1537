# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 18_ellipsoid_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/18_ellipsoid.stl, mass: 0.082, xy: [0.469, -0.047], yaw: 4.592, max_regions: 1}
environment: {kind: table, height: 0.704, distance: 0.305}
method: ellipsoid
