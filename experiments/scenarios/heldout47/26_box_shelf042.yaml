# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 26_box_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/26_box.obj, mass: 0.168, xy: [0.438, -0.176], yaw: 5.296, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.421, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.294}
method: ellipsoid
