# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 17_prism3_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/17_prism3.obj, mass: 0.065, xy: [0.46, -0.035], yaw: 1.619, max_regions: 1}
environment: {kind: table, height: 0.83, distance: 0.325}
method: ellipsoid
