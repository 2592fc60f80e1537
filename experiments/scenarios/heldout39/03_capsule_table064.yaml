# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 03_capsule_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/03_capsule.stl, mass: 0.165, xy: [0.529, -0.189], yaw: 4.942, max_regions: 1}
environment: {kind: table, height: 0.635, distance: 0.291}
method: ellipsoid
