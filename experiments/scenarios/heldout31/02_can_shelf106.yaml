# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 02_can_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/02_can.stl, mass: 0.494, xy: [0.513, -0.199], yaw: 2.777, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.062, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.372}
method: ellipsoid
