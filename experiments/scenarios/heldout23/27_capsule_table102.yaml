# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 27_capsule_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/27_capsule.stl, mass: 0.169, xy: [0.46, -0.013], yaw: 2.096, max_regions: 1}
environment: {kind: table, height: 1.02, distance: 0.351}
method: ellipsoid
