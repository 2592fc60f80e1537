# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 01_prism6_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/01_prism6.obj, mass: 0.197, xy: [0.532, -0.015], yaw: 0.043, max_regions: 1}
environment: {kind: table, height: 0.424, distance: 0.309}
method: ellipsoid
