# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 13_capsule_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/13_capsule.stl, mass: 0.544, xy: [0.476, -0.173], yaw: 1.254, max_regions: 1}
environment: {kind: table, height: 1.026, distance: 0.287}
method: ellipsoid
