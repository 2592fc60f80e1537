# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 10_revolved_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/10_revolved.stl, mass: 0.156, xy: [0.483, -0.073], yaw: 0.105, max_regions: 3}
environment: {kind: table, height: 1.073, distance: 0.358}
method: ellipsoid
