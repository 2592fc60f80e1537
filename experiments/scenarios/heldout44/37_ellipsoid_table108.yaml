# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 37_ellipsoid_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/37_ellipsoid.stl, mass: 0.243, xy: [0.457, 0.147], yaw: 3.412, max_regions: 1}
environment: {kind: table, height: 1.082, distance: 0.359}
method: ellipsoid
