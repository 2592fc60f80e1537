# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 05_can_shelf087
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/05_can.stl, mass: 0.106, xy: [0.402, 0.085], yaw: 2.865, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.874, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.315}
method: ellipsoid
