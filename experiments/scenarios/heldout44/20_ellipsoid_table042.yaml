# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 20_ellipsoid_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/20_ellipsoid.stl, mass: 0.198, xy: [0.541, -0.238], yaw: 6.062, max_regions: 1}
environment: {kind: table, height: 0.42, distance: 0.324}
method: ellipsoid
