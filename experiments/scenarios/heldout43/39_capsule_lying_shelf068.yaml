# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 39_capsule_lying_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/39_capsule_lying.stl, mass: 0.058, xy: [0.531, -0.175], yaw: 4.927, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.675, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.356}
method: ellipsoid
