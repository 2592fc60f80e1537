# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 32_revolved_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/32_revolved.stl, mass: 0.293, xy: [0.448, 0.023], yaw: 2.842, max_regions: 3}
environment: {kind: table, height: 0.585, distance: 0.363}
method: ellipsoid
