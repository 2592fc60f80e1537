# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 35_revolved_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/35_revolved.stl, mass: 0.303, xy: [0.514, -0.216], yaw: 0.842, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.562, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.376}
method: ellipsoid
