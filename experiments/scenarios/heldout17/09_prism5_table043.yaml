# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 09_prism5_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/09_prism5.stl, mass: 0.221, xy: [0.421, -0.241], yaw: 4.453, max_regions: 1}
environment: {kind: table, height: 0.432, distance: 0.341}
method: ellipsoid
