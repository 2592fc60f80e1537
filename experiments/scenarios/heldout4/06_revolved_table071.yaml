# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 06_revolved_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/06_revolved.stl, mass: 0.113, xy: [0.406, -0.245], yaw: 3.896, max_regions: 3}
environment: {kind: table, height: 0.712, distance: 0.326}
method: ellipsoid
