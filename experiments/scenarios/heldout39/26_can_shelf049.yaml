# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 26_can_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/26_can.stl, mass: 0.202, xy: [0.453, -0.109], yaw: 3.246, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.487, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.36}
method: ellipsoid
