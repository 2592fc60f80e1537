# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 08_sphere_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/08_sphere.stl, mass: 0.204, xy: [0.469, -0.099], yaw: 3.752, max_regions: 1}
environment: {kind: table, height: 0.528, distance: 0.339}
method: ellipsoid
