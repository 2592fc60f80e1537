# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 20_ellipsoid_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/20_ellipsoid.obj, mass: 0.151, xy: [0.481, -0.073], yaw: 5.664, max_regions: 1}
environment: {kind: table, height: 0.608, distance: 0.322}
method: ellipsoid
