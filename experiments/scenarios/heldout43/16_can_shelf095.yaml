# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 16_can_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/16_can.stl, mass: 0.112, xy: [0.54, 0.121], yaw: 6.137, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.948, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.312}
method: ellipsoid
