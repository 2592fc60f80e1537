# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 27_capsule_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/27_capsule.stl, mass: 0.434, xy: [0.478, -0.075], yaw: 0.915, max_regions: 1}
environment: {kind: table, height: 0.929, distance: 0.292}
method: ellipsoid
