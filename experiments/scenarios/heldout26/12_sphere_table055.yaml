# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 12_sphere_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/12_sphere.stl, mass: 0.187, xy: [0.526, 0.043], yaw: 5.714, max_regions: 1}
environment: {kind: table, height: 0.554, distance: 0.303}
method: ellipsoid
