# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 17_sphere_table040
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/17_sphere.stl, mass: 0.047, xy: [0.449, -0.286], yaw: 3.395, max_regions: 1}
environment: {kind: table, height: 0.401, distance: 0.304}
method: ellipsoid
