# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 17_capsule_lying_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/17_capsule_lying.stl, mass: 0.117, xy: [0.539, 0.062], yaw: 5.8, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.402, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.359}
method: ellipsoid
