# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 07_revolved_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/07_revolved.stl, mass: 0.217, xy: [0.503, -0.285], yaw: 4.904, max_regions: 3}
environment: {kind: table, height: 0.84, distance: 0.337}
method: ellipsoid
