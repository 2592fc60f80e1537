# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 29_ellipsoid_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/29_ellipsoid.obj, mass: 0.097, xy: [0.528, -0.068], yaw: 3.044, max_regions: 1}
environment: {kind: table, height: 0.937, distance: 0.313}
method: ellipsoid
