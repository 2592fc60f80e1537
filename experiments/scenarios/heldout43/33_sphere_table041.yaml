# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 33_sphere_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/33_sphere.stl, mass: 0.434, xy: [0.512, 0.026], yaw: 2.159, max_regions: 1}
environment: {kind: table, height: 0.409, distance: 0.3}
method: ellipsoid
