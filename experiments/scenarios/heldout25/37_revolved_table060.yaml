# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 37_revolved_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/37_revolved.stl, mass: 0.292, xy: [0.53, 0.127], yaw: 4.917, max_regions: 3}
environment: {kind: table, height: 0.605, distance: 0.312}
method: ellipsoid
