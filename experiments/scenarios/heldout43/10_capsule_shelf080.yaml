# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 10_capsule_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/10_capsule.obj, mass: 0.361, xy: [0.402, -0.131], yaw: 3.136, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.802, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.283}
method: ellipsoid
