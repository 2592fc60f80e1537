# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 25_revolved_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/25_revolved.stl, mass: 0.943, xy: [0.499, -0.153], yaw: 4.217, max_regions: 3}
environment: {kind: table, height: 0.577, distance: 0.313}
method: ellipsoid
