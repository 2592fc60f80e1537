# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 17_sphere_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/17_sphere.stl, mass: 0.079, xy: [0.535, -0.055], yaw: 1.776, max_regions: 1}
environment: {kind: table, height: 0.629, distance: 0.355}
method: ellipsoid
