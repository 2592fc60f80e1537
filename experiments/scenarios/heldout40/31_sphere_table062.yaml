# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 31_sphere_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/31_sphere.obj, mass: 0.309, xy: [0.458, 0.032], yaw: 0.436, max_regions: 1}
environment: {kind: table, height: 0.616, distance: 0.285}
method: ellipsoid
