# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 24_prism5_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/24_prism5.stl, mass: 0.269, xy: [0.411, 0.084], yaw: 5.818, max_regions: 1}
environment: {kind: table, height: 1.024, distance: 0.319}
method: ellipsoid
