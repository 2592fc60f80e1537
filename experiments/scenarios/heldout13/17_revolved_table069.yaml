# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 17_revolved_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/17_revolved.stl, mass: 0.354, xy: [0.417, 0.005], yaw: 2.803, max_regions: 3}
environment: {kind: table, height: 0.694, distance: 0.319}
method: ellipsoid
