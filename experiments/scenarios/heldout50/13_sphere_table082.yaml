# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 13_sphere_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/13_sphere.stl, mass: 0.237, xy: [0.509, -0.143], yaw: 0.059, max_regions: 1}
environment: {kind: table, height: 0.82, distance: 0.289}
method: ellipsoid
