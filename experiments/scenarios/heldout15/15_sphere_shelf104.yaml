# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 15_sphere_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/15_sphere.obj, mass: 0.479, xy: [0.463, -0.003], yaw: 1.545, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.041, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.345}
method: ellipsoid
