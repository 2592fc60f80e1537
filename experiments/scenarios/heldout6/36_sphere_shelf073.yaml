# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 36_sphere_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/36_sphere.stl, mass: 0.193, xy: [0.443, -0.161], yaw: 5.433, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.73, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.314}
method: ellipsoid
