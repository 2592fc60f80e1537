# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 26_revolved_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/26_revolved.obj, mass: 0.936, xy: [0.539, 0.02], yaw: 5.24, max_regions: 3}
environment: {kind: table, height: 0.547, distance: 0.301}
method: ellipsoid
