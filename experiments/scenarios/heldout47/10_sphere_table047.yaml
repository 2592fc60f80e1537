# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 10_sphere_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/10_sphere.stl, mass: 0.058, xy: [0.524, -0.182], yaw: 3.311, max_regions: 1}
environment: {kind: table, height: 0.468, distance: 0.298}
method: ellipsoid
