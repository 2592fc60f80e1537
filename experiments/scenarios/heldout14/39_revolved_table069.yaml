# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 39_revolved_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/39_revolved.stl, mass: 0.38, xy: [0.545, -0.266], yaw: 1.557, max_regions: 3}
environment: {kind: table, height: 0.688, distance: 0.314}
method: ellipsoid
