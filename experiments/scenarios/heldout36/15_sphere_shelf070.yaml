# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 15_sphere_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/15_sphere.stl, mass: 0.038, xy: [0.476, -0.132], yaw: 0.62, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.697, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.309}
method: ellipsoid
