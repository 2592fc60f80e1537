# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 11_revolved_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/11_revolved.stl, mass: 0.282, xy: [0.474, -0.251], yaw: 2.019, max_regions: 3}
environment: {kind: table, height: 1.073, distance: 0.349}
method: ellipsoid
