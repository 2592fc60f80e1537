# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 10_ellipsoid_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/10_ellipsoid.obj, mass: 0.074, xy: [0.533, -0.099], yaw: 5.087, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.54, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.292}
method: ellipsoid
