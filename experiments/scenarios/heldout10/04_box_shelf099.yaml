# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 04_box_shelf099
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/04_box.obj, mass: 0.132, xy: [0.439, 0.12], yaw: 0.883, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.986, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.357}
method: ellipsoid
