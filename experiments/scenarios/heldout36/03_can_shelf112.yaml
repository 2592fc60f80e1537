# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 03_can_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/03_can.stl, mass: 0.149, xy: [0.534, -0.082], yaw: 3.81, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.121, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.367}
method: ellipsoid
