# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 16_capsule_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/16_capsule.stl, mass: 0.126, xy: [0.412, -0.152], yaw: 1.04, max_regions: 1}
environment: {kind: table, height: 1.075, distance: 0.346}
method: ellipsoid
