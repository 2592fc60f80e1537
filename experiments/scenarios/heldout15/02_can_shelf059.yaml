# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 02_can_shelf059
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/02_can.stl, mass: 0.054, xy: [0.439, -0.127], yaw: 4.612, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.587, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.335}
method: ellipsoid
