# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 35_box_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/35_box.stl, mass: 0.485, xy: [0.479, -0.157], yaw: 0.75, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.968, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.29}
method: ellipsoid
