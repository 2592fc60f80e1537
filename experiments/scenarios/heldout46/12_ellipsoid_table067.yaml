# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 12_ellipsoid_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/12_ellipsoid.stl, mass: 0.095, xy: [0.44, -0.021], yaw: 1.037, max_regions: 1}
environment: {kind: table, height: 0.668, distance: 0.341}
method: ellipsoid
