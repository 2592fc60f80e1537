# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 08_can_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/08_can.stl, mass: 0.149, xy: [0.432, -0.227], yaw: 6.271, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.619, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.287}
method: ellipsoid
