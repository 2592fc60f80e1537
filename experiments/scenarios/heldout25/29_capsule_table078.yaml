# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 29_capsule_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/29_capsule.stl, mass: 0.438, xy: [0.533, -0.033], yaw: 3.051, max_regions: 1}
environment: {kind: table, height: 0.78, distance: 0.343}
method: ellipsoid
