# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 19_sphere_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/19_sphere.stl, mass: 0.329, xy: [0.463, -0.019], yaw: 1.99, max_regions: 1}
environment: {kind: table, height: 0.851, distance: 0.325}
method: ellipsoid
