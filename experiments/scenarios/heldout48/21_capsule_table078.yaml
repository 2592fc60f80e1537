# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 21_capsule_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/21_capsule.stl, mass: 0.393, xy: [0.546, -0.199], yaw: 3.594, max_regions: 1}
environment: {kind: table, height: 0.775, distance: 0.307}
method: ellipsoid
