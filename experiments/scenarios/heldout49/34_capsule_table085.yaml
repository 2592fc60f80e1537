# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 34_capsule_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/34_capsule.stl, mass: 0.121, xy: [0.524, 0.067], yaw: 0.662, max_regions: 1}
environment: {kind: table, height: 0.849, distance: 0.367}
method: ellipsoid
