# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 00_sphere_shelf066
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/00_sphere.stl, mass: 0.145, xy: [0.408, 0.083], yaw: 0.056, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.664, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.292}
method: ellipsoid
