# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 26_capsule_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/26_capsule.stl, mass: 0.201, xy: [0.469, 0.061], yaw: 3.16, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.039, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.35}
method: ellipsoid
