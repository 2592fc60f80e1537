# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 26_revolved_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/26_revolved.stl, mass: 0.673, xy: [0.513, -0.091], yaw: 0.457, max_regions: 3}
environment: {kind: table, height: 0.934, distance: 0.357}
method: ellipsoid
