# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 27_sphere_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/27_sphere.stl, mass: 0.047, xy: [0.446, -0.223], yaw: 3.357, max_regions: 1}
environment: {kind: table, height: 0.853, distance: 0.376}
method: ellipsoid
