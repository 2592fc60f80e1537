# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 26_sphere_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/26_sphere.obj, mass: 0.18, xy: [0.543, -0.083], yaw: 4.121, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.795, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.302}
method: ellipsoid
