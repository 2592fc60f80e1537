# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 30_revolved_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/30_revolved.stl, mass: 0.588, xy: [0.509, -0.205], yaw: 1.283, max_regions: 3}
environment: {kind: table, height: 0.532, distance: 0.296}
method: ellipsoid
