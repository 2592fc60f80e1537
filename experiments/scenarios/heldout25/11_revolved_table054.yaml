# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 11_revolved_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/11_revolved.stl, mass: 0.171, xy: [0.507, -0.11], yaw: 1.338, max_regions: 3}
environment: {kind: table, height: 0.541, distance: 0.304}
method: ellipsoid
