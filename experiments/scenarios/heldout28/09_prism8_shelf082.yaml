# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 09_prism8_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/09_prism8.obj, mass: 0.635, xy: [0.457, 0.053], yaw: 3.354, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.82, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.312}
method: ellipsoid
