# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 26_sphere_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/26_sphere.obj, mass: 0.103, xy: [0.446, 0.044], yaw: 4.733, max_regions: 1}
environment: {kind: table, height: 0.972, distance: 0.313}
method: ellipsoid
