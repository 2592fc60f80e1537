# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 06_prism7_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/06_prism7.obj, mass: 0.116, xy: [0.415, -0.085], yaw: 3.779, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.415, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.29}
method: ellipsoid
