# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 19_ellipsoid_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/19_ellipsoid.stl, mass: 0.229, xy: [0.518, -0.198], yaw: 1.281, max_regions: 1}
environment: {kind: table, height: 1.053, distance: 0.319}
method: ellipsoid
