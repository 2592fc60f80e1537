# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 11_revolved_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/11_revolved.stl, mass: 0.19, xy: [0.503, -0.164], yaw: 3.976, max_regions: 3}
environment: {kind: table, height: 1.061, distance: 0.362}
method: ellipsoid
