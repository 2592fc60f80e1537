# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 32_sphere_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/32_sphere.obj, mass: 0.183, xy: [0.514, -0.041], yaw: 2.192, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.757, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.375}
method: ellipsoid
