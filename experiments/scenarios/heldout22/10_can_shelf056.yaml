# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 10_can_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/10_can.stl, mass: 0.237, xy: [0.523, -0.033], yaw: 5.584, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.565, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.354}
method: ellipsoid
