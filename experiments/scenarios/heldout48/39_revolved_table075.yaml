# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 39_revolved_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/39_revolved.stl, mass: 1.055, xy: [0.55, -0.125], yaw: 0.78, max_regions: 3}
environment: {kind: table, height: 0.746, distance: 0.338}
method: ellipsoid
