# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 30_ellipsoid_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/30_ellipsoid.stl, mass: 0.189, xy: [0.45, -0.034], yaw: 4.491, max_regions: 1}
environment: {kind: table, height: 0.462, distance: 0.305}
method: ellipsoid
