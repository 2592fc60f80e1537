# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 03_box_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/03_box.stl, mass: 0.146, xy: [0.532, 0.119], yaw: 0.988, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.84, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.326}
method: ellipsoid
