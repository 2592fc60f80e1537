# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 19_capsule_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/19_capsule.stl, mass: 0.319, xy: [0.484, -0.197], yaw: 4.122, max_regions: 1}
environment: {kind: table, height: 0.406, distance: 0.326}
method: ellipsoid
