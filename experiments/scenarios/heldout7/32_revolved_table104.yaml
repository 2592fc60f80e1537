# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 32_revolved_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/32_revolved.stl, mass: 0.384, xy: [0.55, 0.102], yaw: 2.766, max_regions: 3}
environment: {kind: table, height: 1.038, distance: 0.361}
method: ellipsoid
