# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 08_revolved_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/08_revolved.stl, mass: 0.492, xy: [0.462, -0.006], yaw: 3.424, max_regions: 3}
environment: {kind: table, height: 0.854, distance: 0.283}
method: ellipsoid
