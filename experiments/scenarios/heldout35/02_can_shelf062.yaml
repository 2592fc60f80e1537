# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 02_can_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/02_can.stl, mass: 0.146, xy: [0.492, -0.115], yaw: 5.932, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.616, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.357}
method: ellipsoid
