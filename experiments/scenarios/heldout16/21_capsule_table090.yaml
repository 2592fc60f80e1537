# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 21_capsule_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/21_capsule.stl, mass: 0.088, xy: [0.468, -0.295], yaw: 4.199, max_regions: 1}
environment: {kind: table, height: 0.899, distance: 0.362}
method: ellipsoid
