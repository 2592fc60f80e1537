# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 27_sphere_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/27_sphere.stl, mass: 0.039, xy: [0.45, -0.026], yaw: 5.66, max_regions: 1}
environment: {kind: table, height: 0.947, distance: 0.346}
method: ellipsoid
