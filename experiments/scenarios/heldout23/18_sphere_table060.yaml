# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 18_sphere_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/18_sphere.stl, mass: 0.121, xy: [0.457, -0.28], yaw: 1.823, max_regions: 1}
environment: {kind: table, height: 0.599, distance: 0.357}
method: ellipsoid
