# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 05_revolved_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/05_revolved.stl, mass: 0.254, xy: [0.537, 0.08], yaw: 3.509, max_regions: 3}
environment: {kind: table, height: 0.723, distance: 0.318}
method: ellipsoid
