# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 11_ellipsoid_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/11_ellipsoid.stl, mass: 0.184, xy: [0.544, -0.178], yaw: 0.098, max_regions: 1}
environment: {kind: table, height: 0.766, distance: 0.362}
method: ellipsoid
