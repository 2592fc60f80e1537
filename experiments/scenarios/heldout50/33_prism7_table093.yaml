# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 33_prism7_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/33_prism7.stl, mass: 0.172, xy: [0.456, -0.186], yaw: 0.08, max_regions: 1}
environment: {kind: table, height: 0.926, distance: 0.373}
method: ellipsoid
