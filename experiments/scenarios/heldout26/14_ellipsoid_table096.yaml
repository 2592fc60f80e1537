# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 14_ellipsoid_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/14_ellipsoid.stl, mass: 0.319, xy: [0.437, -0.291], yaw: 3.2, max_regions: 1}
environment: {kind: table, height: 0.955, distance: 0.29}
method: ellipsoid
