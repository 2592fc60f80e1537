# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 12_sphere_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/12_sphere.obj, mass: 0.038, xy: [0.508, -0.004], yaw: 5.226, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.038, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.309}
method: ellipsoid
