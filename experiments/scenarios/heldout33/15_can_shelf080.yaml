# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 15_can_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/15_can.obj, mass: 0.779, xy: [0.456, -0.086], yaw: 1.566, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.795, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.307}
method: ellipsoid
