# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 21_ellipsoid_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/21_ellipsoid.stl, mass: 0.132, xy: [0.437, -0.039], yaw: 4.534, max_regions: 1}
environment: {kind: table, height: 0.805, distance: 0.33}
method: ellipsoid
