# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 06_can_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/06_can.obj, mass: 0.169, xy: [0.541, 0.02], yaw: 3.775, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.741, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.32}
method: ellipsoid
