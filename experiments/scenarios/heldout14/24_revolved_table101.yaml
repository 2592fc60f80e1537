# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 24_revolved_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/24_revolved.stl, mass: 0.426, xy: [0.536, -0.11], yaw: 5.6, max_regions: 3}
environment: {kind: table, height: 1.014, distance: 0.306}
method: ellipsoid
