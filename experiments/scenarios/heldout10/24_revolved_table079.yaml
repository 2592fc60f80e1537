# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 24_revolved_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/24_revolved.stl, mass: 0.851, xy: [0.441, -0.201], yaw: 2.405, max_regions: 3}
environment: {kind: table, height: 0.786, distance: 0.35}
method: ellipsoid
