# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 04_sphere_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/04_sphere.obj, mass: 0.313, xy: [0.527, -0.207], yaw: 5.144, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.805, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.362}
method: ellipsoid
