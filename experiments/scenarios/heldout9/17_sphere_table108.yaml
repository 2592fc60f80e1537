# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 17_sphere_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/17_sphere.stl, mass: 0.121, xy: [0.51, -0.039], yaw: 1.233, max_regions: 1}
environment: {kind: table, height: 1.083, distance: 0.367}
method: ellipsoid
