# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 20_box_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/20_box.obj, mass: 0.271, xy: [0.418, -0.126], yaw: 6.154, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.93, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.293}
method: ellipsoid
