# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 29_revolved_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/29_revolved.stl, mass: 0.585, xy: [0.43, -0.151], yaw: 0.796, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.863, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.325}
method: ellipsoid
