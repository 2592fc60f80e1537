# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 26_sphere_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/26_sphere.stl, mass: 0.09, xy: [0.546, 0.069], yaw: 2.824, max_regions: 1}
environment: {kind: table, height: 1.07, distance: 0.377}
method: ellipsoid
