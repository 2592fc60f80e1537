# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 08_can_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/08_can.obj, mass: 0.19, xy: [0.527, -0.238], yaw: 3.409, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.108, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.348}
method: ellipsoid
