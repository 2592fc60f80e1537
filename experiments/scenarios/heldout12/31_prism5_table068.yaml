# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 31_prism5_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/31_prism5.obj, mass: 0.122, xy: [0.521, -0.221], yaw: 0.492, max_regions: 1}
environment: {kind: table, height: 0.678, distance: 0.285}
method: ellipsoid
