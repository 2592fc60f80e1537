# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 29_revolved_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/29_revolved.stl, mass: 0.375, xy: [0.421, -0.082], yaw: 0.454, max_regions: 3}
environment: {kind: table, height: 0.638, distance: 0.326}
method: ellipsoid
