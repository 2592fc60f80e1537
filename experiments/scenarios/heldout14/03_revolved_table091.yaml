# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 03_revolved_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/03_revolved.stl, mass: 0.529, xy: [0.543, -0.032], yaw: 0.3, max_regions: 3}
environment: {kind: table, height: 0.914, distance: 0.328}
method: ellipsoid
