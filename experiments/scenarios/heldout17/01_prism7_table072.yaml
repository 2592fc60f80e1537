# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 01_prism7_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/01_prism7.stl, mass: 0.102, xy: [0.458, 0.032], yaw: 3.994, max_regions: 1}
environment: {kind: table, height: 0.719, distance: 0.281}
method: ellipsoid
