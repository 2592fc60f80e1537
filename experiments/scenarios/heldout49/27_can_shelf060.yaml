# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 27_can_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/27_can.stl, mass: 0.261, xy: [0.489, 0.033], yaw: 3.96, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.596, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.32}
method: ellipsoid
