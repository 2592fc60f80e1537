# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 18_ellipsoid_table065
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/18_ellipsoid.stl, mass: 0.104, xy: [0.542, -0.073], yaw: 1.572, max_regions: 1}
environment: {kind: table, height: 0.649, distance: 0.375}
method: ellipsoid
